# A heavier version of the thesis's experiment: 400 non-rigid objects (12 modes, 182 vertices
# each) in a pile of two layers on the floor, neighbours touching, the upper layer falling into
# the hollows of the lower one; the four corners of the base are held by point-position
# constraints and each base edge by point-to-point ones. Used by launch_scripts/scaling.sh:
# at this size computation dominates communication, as it did in 1992. Objects are listed in
# order of x (then y, z), so the default partition into contiguous blocks gives each node a
# strip of the pile, and only the pairs along a strip's edge are tested on two nodes.
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
bounds: {min: [-20, -20, -1], max: [20, 20, 10]}
objects:
  - id: 1
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0, 0.1]
  - id: 2
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0.198, 0.1]
  - id: 3
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0.396, 0.1]
  - id: 4
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0.594, 0.1]
  - id: 5
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0.792, 0.1]
  - id: 6
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0.99, 0.1]
  - id: 7
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 1.188, 0.1]
  - id: 8
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 1.386, 0.1]
  - id: 9
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 1.584, 0.1]
  - id: 10
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 1.782, 0.1]
  - id: 11
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 1.98, 0.1]
  - id: 12
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 2.178, 0.1]
  - id: 13
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 2.376, 0.1]
  - id: 14
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 2.574, 0.1]
  - id: 15
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 2.772, 0.1]
  - id: 16
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 2.97, 0.1]
  - id: 17
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 3.168, 0.1]
  - id: 18
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 19
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 20
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 21
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 22
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 23
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 24
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 25
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 0, 0.1]
  - id: 26
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 0.198, 0.1]
  - id: 27
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 0.396, 0.1]
  - id: 28
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 0.594, 0.1]
  - id: 29
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 0.792, 0.1]
  - id: 30
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 0.99, 0.1]
  - id: 31
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 1.188, 0.1]
  - id: 32
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 1.386, 0.1]
  - id: 33
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 1.584, 0.1]
  - id: 34
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 1.782, 0.1]
  - id: 35
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 1.98, 0.1]
  - id: 36
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 2.178, 0.1]
  - id: 37
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 2.376, 0.1]
  - id: 38
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 2.574, 0.1]
  - id: 39
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 2.772, 0.1]
  - id: 40
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 2.97, 0.1]
  - id: 41
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.198, 3.168, 0.1]
  - id: 42
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 43
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 44
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 45
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 46
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 47
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 48
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 49
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 0, 0.1]
  - id: 50
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 0.198, 0.1]
  - id: 51
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 0.396, 0.1]
  - id: 52
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 0.594, 0.1]
  - id: 53
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 0.792, 0.1]
  - id: 54
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 0.99, 0.1]
  - id: 55
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 1.188, 0.1]
  - id: 56
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 1.386, 0.1]
  - id: 57
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 1.584, 0.1]
  - id: 58
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 1.782, 0.1]
  - id: 59
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 1.98, 0.1]
  - id: 60
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 2.178, 0.1]
  - id: 61
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 2.376, 0.1]
  - id: 62
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 2.574, 0.1]
  - id: 63
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 2.772, 0.1]
  - id: 64
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 2.97, 0.1]
  - id: 65
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.396, 3.168, 0.1]
  - id: 66
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 67
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 68
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 69
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 70
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 71
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 72
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.495, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 73
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 0, 0.1]
  - id: 74
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 0.198, 0.1]
  - id: 75
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 0.396, 0.1]
  - id: 76
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 0.594, 0.1]
  - id: 77
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 0.792, 0.1]
  - id: 78
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 0.99, 0.1]
  - id: 79
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 1.188, 0.1]
  - id: 80
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 1.386, 0.1]
  - id: 81
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 1.584, 0.1]
  - id: 82
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 1.782, 0.1]
  - id: 83
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 1.98, 0.1]
  - id: 84
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 2.178, 0.1]
  - id: 85
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 2.376, 0.1]
  - id: 86
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 2.574, 0.1]
  - id: 87
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 2.772, 0.1]
  - id: 88
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 2.97, 0.1]
  - id: 89
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.594, 3.168, 0.1]
  - id: 90
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 91
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 92
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 93
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 94
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 95
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 96
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.693, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 97
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 0, 0.1]
  - id: 98
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 0.198, 0.1]
  - id: 99
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 0.396, 0.1]
  - id: 100
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 0.594, 0.1]
  - id: 101
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 0.792, 0.1]
  - id: 102
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 0.99, 0.1]
  - id: 103
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 1.188, 0.1]
  - id: 104
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 1.386, 0.1]
  - id: 105
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 1.584, 0.1]
  - id: 106
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 1.782, 0.1]
  - id: 107
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 1.98, 0.1]
  - id: 108
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 2.178, 0.1]
  - id: 109
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 2.376, 0.1]
  - id: 110
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 2.574, 0.1]
  - id: 111
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 2.772, 0.1]
  - id: 112
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 2.97, 0.1]
  - id: 113
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.792, 3.168, 0.1]
  - id: 114
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 115
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 116
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 117
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 118
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 119
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 120
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.891, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 121
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 0, 0.1]
  - id: 122
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 0.198, 0.1]
  - id: 123
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 0.396, 0.1]
  - id: 124
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 0.594, 0.1]
  - id: 125
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 0.792, 0.1]
  - id: 126
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 0.99, 0.1]
  - id: 127
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 1.188, 0.1]
  - id: 128
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 1.386, 0.1]
  - id: 129
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 1.584, 0.1]
  - id: 130
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 1.782, 0.1]
  - id: 131
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 1.98, 0.1]
  - id: 132
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 2.178, 0.1]
  - id: 133
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 2.376, 0.1]
  - id: 134
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 2.574, 0.1]
  - id: 135
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 2.772, 0.1]
  - id: 136
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 2.97, 0.1]
  - id: 137
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.99, 3.168, 0.1]
  - id: 138
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 139
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 140
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 141
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 142
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 143
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 144
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.089, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 145
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 0, 0.1]
  - id: 146
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 0.198, 0.1]
  - id: 147
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 0.396, 0.1]
  - id: 148
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 0.594, 0.1]
  - id: 149
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 0.792, 0.1]
  - id: 150
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 0.99, 0.1]
  - id: 151
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 1.188, 0.1]
  - id: 152
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 1.386, 0.1]
  - id: 153
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 1.584, 0.1]
  - id: 154
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 1.782, 0.1]
  - id: 155
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 1.98, 0.1]
  - id: 156
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 2.178, 0.1]
  - id: 157
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 2.376, 0.1]
  - id: 158
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 2.574, 0.1]
  - id: 159
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 2.772, 0.1]
  - id: 160
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 2.97, 0.1]
  - id: 161
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.188, 3.168, 0.1]
  - id: 162
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 163
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 164
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 165
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 166
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 167
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 168
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.287, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 169
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 0, 0.1]
  - id: 170
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 0.198, 0.1]
  - id: 171
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 0.396, 0.1]
  - id: 172
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 0.594, 0.1]
  - id: 173
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 0.792, 0.1]
  - id: 174
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 0.99, 0.1]
  - id: 175
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 1.188, 0.1]
  - id: 176
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 1.386, 0.1]
  - id: 177
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 1.584, 0.1]
  - id: 178
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 1.782, 0.1]
  - id: 179
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 1.98, 0.1]
  - id: 180
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 2.178, 0.1]
  - id: 181
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 2.376, 0.1]
  - id: 182
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 2.574, 0.1]
  - id: 183
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 2.772, 0.1]
  - id: 184
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 2.97, 0.1]
  - id: 185
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.386, 3.168, 0.1]
  - id: 186
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 187
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 188
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 189
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 190
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 191
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 192
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.485, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 193
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 0, 0.1]
  - id: 194
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 0.198, 0.1]
  - id: 195
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 0.396, 0.1]
  - id: 196
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 0.594, 0.1]
  - id: 197
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 0.792, 0.1]
  - id: 198
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 0.99, 0.1]
  - id: 199
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 1.188, 0.1]
  - id: 200
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 1.386, 0.1]
  - id: 201
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 1.584, 0.1]
  - id: 202
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 1.782, 0.1]
  - id: 203
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 1.98, 0.1]
  - id: 204
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 2.178, 0.1]
  - id: 205
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 2.376, 0.1]
  - id: 206
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 2.574, 0.1]
  - id: 207
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 2.772, 0.1]
  - id: 208
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 2.97, 0.1]
  - id: 209
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.584, 3.168, 0.1]
  - id: 210
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 211
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 212
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 213
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 214
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 215
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 216
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.683, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 217
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 0, 0.1]
  - id: 218
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 0.198, 0.1]
  - id: 219
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 0.396, 0.1]
  - id: 220
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 0.594, 0.1]
  - id: 221
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 0.792, 0.1]
  - id: 222
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 0.99, 0.1]
  - id: 223
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 1.188, 0.1]
  - id: 224
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 1.386, 0.1]
  - id: 225
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 1.584, 0.1]
  - id: 226
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 1.782, 0.1]
  - id: 227
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 1.98, 0.1]
  - id: 228
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 2.178, 0.1]
  - id: 229
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 2.376, 0.1]
  - id: 230
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 2.574, 0.1]
  - id: 231
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 2.772, 0.1]
  - id: 232
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 2.97, 0.1]
  - id: 233
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.782, 3.168, 0.1]
  - id: 234
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 235
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 236
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 237
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 238
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 239
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 240
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.881, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 241
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 0, 0.1]
  - id: 242
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 0.198, 0.1]
  - id: 243
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 0.396, 0.1]
  - id: 244
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 0.594, 0.1]
  - id: 245
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 0.792, 0.1]
  - id: 246
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 0.99, 0.1]
  - id: 247
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 1.188, 0.1]
  - id: 248
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 1.386, 0.1]
  - id: 249
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 1.584, 0.1]
  - id: 250
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 1.782, 0.1]
  - id: 251
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 1.98, 0.1]
  - id: 252
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 2.178, 0.1]
  - id: 253
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 2.376, 0.1]
  - id: 254
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 2.574, 0.1]
  - id: 255
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 2.772, 0.1]
  - id: 256
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 2.97, 0.1]
  - id: 257
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [1.98, 3.168, 0.1]
  - id: 258
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 259
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 260
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 261
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 262
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 263
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 264
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.079, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 265
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 0, 0.1]
  - id: 266
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 0.198, 0.1]
  - id: 267
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 0.396, 0.1]
  - id: 268
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 0.594, 0.1]
  - id: 269
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 0.792, 0.1]
  - id: 270
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 0.99, 0.1]
  - id: 271
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 1.188, 0.1]
  - id: 272
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 1.386, 0.1]
  - id: 273
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 1.584, 0.1]
  - id: 274
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 1.782, 0.1]
  - id: 275
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 1.98, 0.1]
  - id: 276
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 2.178, 0.1]
  - id: 277
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 2.376, 0.1]
  - id: 278
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 2.574, 0.1]
  - id: 279
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 2.772, 0.1]
  - id: 280
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 2.97, 0.1]
  - id: 281
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.178, 3.168, 0.1]
  - id: 282
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 283
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 284
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 285
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 286
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 287
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 288
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.277, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 289
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 0, 0.1]
  - id: 290
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 0.198, 0.1]
  - id: 291
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 0.396, 0.1]
  - id: 292
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 0.594, 0.1]
  - id: 293
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 0.792, 0.1]
  - id: 294
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 0.99, 0.1]
  - id: 295
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 1.188, 0.1]
  - id: 296
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 1.386, 0.1]
  - id: 297
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 1.584, 0.1]
  - id: 298
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 1.782, 0.1]
  - id: 299
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 1.98, 0.1]
  - id: 300
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 2.178, 0.1]
  - id: 301
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 2.376, 0.1]
  - id: 302
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 2.574, 0.1]
  - id: 303
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 2.772, 0.1]
  - id: 304
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 2.97, 0.1]
  - id: 305
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.376, 3.168, 0.1]
  - id: 306
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 307
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 308
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 309
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 310
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 311
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 312
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.475, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 313
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 0, 0.1]
  - id: 314
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 0.198, 0.1]
  - id: 315
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 0.396, 0.1]
  - id: 316
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 0.594, 0.1]
  - id: 317
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 0.792, 0.1]
  - id: 318
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 0.99, 0.1]
  - id: 319
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 1.188, 0.1]
  - id: 320
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 1.386, 0.1]
  - id: 321
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 1.584, 0.1]
  - id: 322
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 1.782, 0.1]
  - id: 323
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 1.98, 0.1]
  - id: 324
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 2.178, 0.1]
  - id: 325
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 2.376, 0.1]
  - id: 326
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 2.574, 0.1]
  - id: 327
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 2.772, 0.1]
  - id: 328
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 2.97, 0.1]
  - id: 329
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.574, 3.168, 0.1]
  - id: 330
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 331
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 332
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 333
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 334
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 335
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 336
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.673, 1.287, 0.32]
    velocity: [0, 0, -0.5]
  - id: 337
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 0, 0.1]
  - id: 338
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 0.198, 0.1]
  - id: 339
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 0.396, 0.1]
  - id: 340
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 0.594, 0.1]
  - id: 341
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 0.792, 0.1]
  - id: 342
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 0.99, 0.1]
  - id: 343
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 1.188, 0.1]
  - id: 344
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 1.386, 0.1]
  - id: 345
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 1.584, 0.1]
  - id: 346
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 1.782, 0.1]
  - id: 347
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 1.98, 0.1]
  - id: 348
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 2.178, 0.1]
  - id: 349
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 2.376, 0.1]
  - id: 350
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 2.574, 0.1]
  - id: 351
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 2.772, 0.1]
  - id: 352
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 2.97, 0.1]
  - id: 353
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.772, 3.168, 0.1]
  - id: 354
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 0.099, 0.3]
    velocity: [0, 0, -0.5]
  - id: 355
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 0.297, 0.32]
    velocity: [0, 0, -0.5]
  - id: 356
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 0.495, 0.3]
    velocity: [0, 0, -0.5]
  - id: 357
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 0.693, 0.32]
    velocity: [0, 0, -0.5]
  - id: 358
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 0.891, 0.3]
    velocity: [0, 0, -0.5]
  - id: 359
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 1.089, 0.32]
    velocity: [0, 0, -0.5]
  - id: 360
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.871, 1.287, 0.3]
    velocity: [0, 0, -0.5]
  - id: 361
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 0, 0.1]
  - id: 362
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 0.198, 0.1]
  - id: 363
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 0.396, 0.1]
  - id: 364
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 0.594, 0.1]
  - id: 365
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 0.792, 0.1]
  - id: 366
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 0.99, 0.1]
  - id: 367
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 1.188, 0.1]
  - id: 368
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 1.386, 0.1]
  - id: 369
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 1.584, 0.1]
  - id: 370
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 1.782, 0.1]
  - id: 371
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 1.98, 0.1]
  - id: 372
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 2.178, 0.1]
  - id: 373
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 2.376, 0.1]
  - id: 374
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 2.574, 0.1]
  - id: 375
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 2.772, 0.1]
  - id: 376
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 2.97, 0.1]
  - id: 377
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [2.97, 3.168, 0.1]
  - id: 378
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.069, 0.099, 0.32]
    velocity: [0, 0, -0.5]
  - id: 379
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.069, 0.297, 0.3]
    velocity: [0, 0, -0.5]
  - id: 380
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.069, 0.495, 0.32]
    velocity: [0, 0, -0.5]
  - id: 381
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.069, 0.693, 0.3]
    velocity: [0, 0, -0.5]
  - id: 382
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.069, 0.891, 0.32]
    velocity: [0, 0, -0.5]
  - id: 383
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.069, 1.089, 0.3]
    velocity: [0, 0, -0.5]
  - id: 384
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 0, 0.1]
  - id: 385
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 0.198, 0.1]
  - id: 386
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 0.396, 0.1]
  - id: 387
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 0.594, 0.1]
  - id: 388
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 0.792, 0.1]
  - id: 389
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 0.99, 0.1]
  - id: 390
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 1.188, 0.1]
  - id: 391
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 1.386, 0.1]
  - id: 392
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 1.584, 0.1]
  - id: 393
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 1.782, 0.1]
  - id: 394
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 1.98, 0.1]
  - id: 395
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 2.178, 0.1]
  - id: 396
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 2.376, 0.1]
  - id: 397
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 2.574, 0.1]
  - id: 398
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 2.772, 0.1]
  - id: 399
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 2.97, 0.1]
  - id: 400
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [3.168, 3.168, 0.1]
constraints:
  - {type: point_position, a: 1, point_a: [0, 0, 0], target: [0, 0, 0.1], stiffness: 10000}
  - {type: point_position, a: 384, point_a: [0, 0, 0], target: [3.168, 0, 0.1], stiffness: 10000}
  - {type: point_position, a: 17, point_a: [0, 0, 0], target: [0, 3.168, 0.1], stiffness: 10000}
  - {type: point_position, a: 400, point_a: [0, 0, 0], target: [3.168, 3.168, 0.1], stiffness: 10000}
  - {type: point_to_point, a: 25, point_a: [-0.099, 0, 0], b: 1, point_b: [0.099, -0, 0], stiffness: 10000}
  - {type: point_to_point, a: 361, point_a: [0.099, 0, 0], b: 384, point_b: [-0.099, -0, 0], stiffness: 10000}
  - {type: point_to_point, a: 2, point_a: [0, -0.099, 0], b: 1, point_b: [-0, 0.099, 0], stiffness: 10000}
  - {type: point_to_point, a: 16, point_a: [0, 0.099, 0], b: 17, point_b: [-0, -0.099, 0], stiffness: 10000}
  - {type: point_to_point, a: 385, point_a: [0, -0.099, 0], b: 384, point_b: [-0, 0.099, 0], stiffness: 10000}
  - {type: point_to_point, a: 41, point_a: [-0.099, 0, 0], b: 17, point_b: [0.099, -0, 0], stiffness: 10000}
