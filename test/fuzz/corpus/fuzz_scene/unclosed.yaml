world: {dt: 0.01
