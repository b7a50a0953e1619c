# Thirty like objects for the load-leveling experiment (thesis section 2.5.2, figs. 2-6 and
# 2-7): identical non-rigid ellipsoids bouncing on the floor in a 6x5 grid, each row drifting
# toward its neighbour so that collisions keep happening. Every object keeps all 75
# deformation modes over 1442 surface samples, so that computing objects, not messaging, is
# what a node's iteration time measures (about 60 us per object per step here), as in 1992.
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
bounds: {min: [-10, -10, -1], max: [10, 10, 10]}
objects:
  - id: 1
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.75, -0.6, 0.25]
    velocity: [0.3, -0.25, 0]
  - id: 2
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.45, -0.6, 0.4]
    velocity: [0.3, 0.25, 0]
  - id: 3
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.15, -0.6, 0.35]
    velocity: [0.3, -0.25, 0]
  - id: 4
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.15, -0.6, 0.3]
    velocity: [0.3, 0.25, 0]
  - id: 5
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.45, -0.6, 0.25]
    velocity: [0.3, -0.25, 0]
  - id: 6
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.75, -0.6, 0.4]
    velocity: [0.3, 0.25, 0]
  - id: 7
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.75, -0.3, 0.4]
    velocity: [-0.3, -0.25, 0]
  - id: 8
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.45, -0.3, 0.35]
    velocity: [-0.3, 0.25, 0]
  - id: 9
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.15, -0.3, 0.3]
    velocity: [-0.3, -0.25, 0]
  - id: 10
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.15, -0.3, 0.25]
    velocity: [-0.3, 0.25, 0]
  - id: 11
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.45, -0.3, 0.4]
    velocity: [-0.3, -0.25, 0]
  - id: 12
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.75, -0.3, 0.35]
    velocity: [-0.3, 0.25, 0]
  - id: 13
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.75, 0, 0.35]
    velocity: [0.3, -0.25, 0]
  - id: 14
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.45, 0, 0.3]
    velocity: [0.3, 0.25, 0]
  - id: 15
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.15, 0, 0.25]
    velocity: [0.3, -0.25, 0]
  - id: 16
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.15, 0, 0.4]
    velocity: [0.3, 0.25, 0]
  - id: 17
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.45, 0, 0.35]
    velocity: [0.3, -0.25, 0]
  - id: 18
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.75, 0, 0.3]
    velocity: [0.3, 0.25, 0]
  - id: 19
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.75, 0.3, 0.3]
    velocity: [-0.3, -0.25, 0]
  - id: 20
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.45, 0.3, 0.25]
    velocity: [-0.3, 0.25, 0]
  - id: 21
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.15, 0.3, 0.4]
    velocity: [-0.3, -0.25, 0]
  - id: 22
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.15, 0.3, 0.35]
    velocity: [-0.3, 0.25, 0]
  - id: 23
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.45, 0.3, 0.3]
    velocity: [-0.3, -0.25, 0]
  - id: 24
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.75, 0.3, 0.25]
    velocity: [-0.3, 0.25, 0]
  - id: 25
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.75, 0.6, 0.25]
    velocity: [0.3, -0.25, 0]
  - id: 26
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.45, 0.6, 0.4]
    velocity: [0.3, 0.25, 0]
  - id: 27
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [-0.15, 0.6, 0.35]
    velocity: [0.3, -0.25, 0]
  - id: 28
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.15, 0.6, 0.3]
    velocity: [0.3, 0.25, 0]
  - id: 29
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.45, 0.6, 0.25]
    velocity: [0.3, -0.25, 0]
  - id: 30
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 75
    mesh: {vertices: 1442}
    position: [0.75, 0.6, 0.4]
    velocity: [0.3, 0.25, 0]
