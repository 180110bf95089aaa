problem: {[a]: 1}
