# The thesis's experiment (section 2.5.1, figs. 2-4 and 2-5): 25 non-rigid objects, 12 modes,
# 182 vertices and 360 triangles each, with point-position and point-to-point constraints.
# A 4x4 base layer, packed so that neighbours touch from the first step and held together by
# its corners, with a 3x3 layer falling into its hollows: objects move and collide from the
# first steps and the pile keeps more than 20 pairs in contact.
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
bounds: {min: [-5, -5, -1], max: [5, 5, 5]}
objects:
  - id: 1
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.297, -0.297, 0.1]
  - id: 2
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.099, -0.297, 0.1]
  - id: 3
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, -0.297, 0.1]
  - id: 4
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, -0.297, 0.1]
  - id: 5
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.297, -0.099, 0.1]
  - id: 6
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.099, -0.099, 0.1]
  - id: 7
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, -0.099, 0.1]
  - id: 8
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, -0.099, 0.1]
  - id: 9
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.297, 0.099, 0.1]
  - id: 10
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.099, 0.099, 0.1]
  - id: 11
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.099, 0.1]
  - id: 12
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.099, 0.1]
  - id: 13
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.9, 0.9]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.297, 0.297, 0.1]
  - id: 14
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.099, 0.297, 0.1]
  - id: 15
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.8, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.099, 0.297, 0.1]
  - id: 16
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.297, 0.297, 0.1]
  - id: 17
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.2, -0.2, 0.3]
    velocity: [0, 0, -0.5]
  - id: 18
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, -0.2, 0.32]
    velocity: [0, 0, -0.5]
  - id: 19
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.2, -0.2, 0.3]
    velocity: [0, 0, -0.5]
  - id: 20
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.2, 0, 0.32]
    velocity: [0, 0, -0.5]
  - id: 21
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0, 0.3]
    velocity: [0, 0, -0.5]
  - id: 22
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.2, 0, 0.32]
    velocity: [0, 0, -0.5]
  - id: 23
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [-0.2, 0.2, 0.3]
    velocity: [0, 0, -0.5]
  - id: 24
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0, 0.2, 0.32]
    velocity: [0, 0, -0.5]
  - id: 25
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 12
    mesh: {vertices: 182}
    position: [0.2, 0.2, 0.3]
    velocity: [0, 0, -0.5]
constraints:
  - {type: point_position, a: 1, point_a: [0, 0, 0], target: [-0.297, -0.297, 0.1], stiffness: 20000}
  - {type: point_position, a: 4, point_a: [0, 0, 0], target: [0.297, -0.297, 0.1], stiffness: 20000}
  - {type: point_position, a: 13, point_a: [0, 0, 0], target: [-0.297, 0.297, 0.1], stiffness: 20000}
  - {type: point_position, a: 16, point_a: [0, 0, 0], target: [0.297, 0.297, 0.1], stiffness: 20000}
  - {type: point_position, a: 6, point_a: [0, 0, 0], target: [-0.099, -0.099, 0.1], stiffness: 20000}
  - {type: point_to_point, a: 5, point_a: [0, -0.099, 0], b: 1, point_b: [-0, 0.099, 0], stiffness: 20000}
  - {type: point_to_point, a: 9, point_a: [0, 0.099, 0], b: 13, point_b: [-0, -0.099, 0], stiffness: 20000}
  - {type: point_to_point, a: 8, point_a: [0, -0.099, 0], b: 4, point_b: [-0, 0.099, 0], stiffness: 20000}
  - {type: point_to_point, a: 12, point_a: [0, 0.099, 0], b: 16, point_b: [-0, -0.099, 0], stiffness: 20000}
  - {type: point_to_point, a: 2, point_a: [-0.099, 0, 0], b: 1, point_b: [0.099, -0, 0], stiffness: 20000}
  - {type: point_to_point, a: 3, point_a: [0.099, 0, 0], b: 4, point_b: [-0.099, -0, 0], stiffness: 20000}
  - {type: point_to_point, a: 14, point_a: [-0.099, 0, 0], b: 13, point_b: [0.099, -0, 0], stiffness: 20000}
  - {type: point_to_point, a: 15, point_a: [0.099, 0, 0], b: 16, point_b: [-0.099, -0, 0], stiffness: 20000}
