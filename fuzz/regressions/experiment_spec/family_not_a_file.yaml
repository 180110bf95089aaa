methods: [nac]
suite: {families: [/dev/zero]}
