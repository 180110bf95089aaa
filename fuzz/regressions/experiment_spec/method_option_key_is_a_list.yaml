methods: [{name: nac, options: {[x]: 1}}]
