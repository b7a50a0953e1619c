objects:
  - id: 1
    model: {a: [1, 1, 1], e: [1, 1]}
