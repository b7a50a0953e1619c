# A human figure of ten rigid superquadrics and nine point-to-point joints (thesis fig. 2-8),
# hanging like a marionette from a point-position constraint on the top of its head. At step
# 3000 (3 s) the constraint holding up the head is deleted and the figure falls and comes to its
# second rest state, lying on the floor. Head: 240 triangles; the other parts: 48 each.
# Joint stiffnesses are as high as the explicit step allows for each joint's effective mass.
dt: 0.001
gravity: [0, 0, -9.81]
drag: {linear: 0.5, angular: 0.5}
floor: {height: 0.0}
bounds: {min: [-5, -5, -1], max: [5, 5, 5]}
objects:
  - id: 1
    name: head
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 122}
    position: [0, 0, 2]
  - id: 2
    name: torso
    shape: {size: [0.17, 0.1, 0.3], exponents: [0.6, 0.8]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [0, 0, 1.55]
  - id: 3
    name: upper_arm_r
    shape: {size: [0.045, 0.045, 0.15], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [0.23, 0, 1.68]
  - id: 4
    name: upper_arm_l
    shape: {size: [0.045, 0.045, 0.15], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [-0.23, 0, 1.68]
  - id: 5
    name: lower_arm_r
    shape: {size: [0.04, 0.04, 0.14], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [0.23, 0, 1.36]
  - id: 6
    name: lower_arm_l
    shape: {size: [0.04, 0.04, 0.14], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [-0.23, 0, 1.36]
  - id: 7
    name: upper_leg_r
    shape: {size: [0.07, 0.07, 0.22], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [0.09, 0, 1.01]
  - id: 8
    name: upper_leg_l
    shape: {size: [0.07, 0.07, 0.22], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [-0.09, 0, 1.01]
  - id: 9
    name: lower_leg_r
    shape: {size: [0.055, 0.055, 0.22], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [0.09, 0, 0.54]
  - id: 10
    name: lower_leg_l
    shape: {size: [0.055, 0.055, 0.22], exponents: [0.6, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 0
    mesh: {vertices: 26}
    position: [-0.09, 0, 0.54]
constraints:
  - {type: point_to_point, a: 1, point_a: [0, 0, -0.135], b: 2, point_b: [0, 0, 0.315], stiffness: 100000}
  - {type: point_to_point, a: 2, point_a: [0.21, 0, 0.28], b: 3, point_b: [-0.02, 0, 0.15], stiffness: 40000}
  - {type: point_to_point, a: 2, point_a: [-0.21, 0, 0.28], b: 4, point_b: [0.02, 0, 0.15], stiffness: 40000}
  - {type: point_to_point, a: 3, point_a: [0, 0, -0.165], b: 5, point_b: [0, 0, 0.155], stiffness: 20000}
  - {type: point_to_point, a: 4, point_a: [0, 0, -0.165], b: 6, point_b: [0, 0, 0.155], stiffness: 20000}
  - {type: point_to_point, a: 2, point_a: [0.09, 0, -0.31], b: 7, point_b: [0, 0, 0.23], stiffness: 100000}
  - {type: point_to_point, a: 2, point_a: [-0.09, 0, -0.31], b: 8, point_b: [0, 0, 0.23], stiffness: 100000}
  - {type: point_to_point, a: 7, point_a: [0, 0, -0.235], b: 9, point_b: [0, 0, 0.235], stiffness: 60000}
  - {type: point_to_point, a: 8, point_a: [0, 0, -0.235], b: 10, point_b: [0, 0, 0.235], stiffness: 60000}
  # the constraint holding up the head
  - {type: point_position, a: 1, point_a: [0, 0, 0.12], target: [0, 0, 2.12], stiffness: 200000, delete_at_step: 3000}
