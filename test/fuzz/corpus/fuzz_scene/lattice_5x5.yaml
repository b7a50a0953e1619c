# A two-dimensional 5x5 lattice of various superquadrics strung together with zero-length
# energy constraints between neighbours (thesis fig. 2-9), hanging from its two top corners.
# It first comes to rest as a sagging net; at step 1500 twelve constraints are deleted (the two
# middle columns of horizontal links, rows 2-5, and four vertical links) and it falls into its
# second rest state. Each object: 26 vertices, 48 triangles, 6 deformation modes. Air drag
# lets the swinging chains come to rest.
dt: 0.002
gravity: [0, 0, -9.81]
drag: {linear: 0.5, angular: 0.5}
floor: {height: 0.0}
bounds: {min: [-5, -5, -1], max: [5, 5, 5]}
objects:
  - id: 1
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.4, 0, 2]
  - id: 2
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.5, 0.5]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.2, 0, 2]
  - id: 3
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 0.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0, 0, 2]
  - id: 4
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.4, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.2, 0, 2]
  - id: 5
    shape: {size: [0.09, 0.09, 0.09], exponents: [1.4, 1.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.4, 0, 2]
  - id: 6
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 0.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.4, 0, 1.8]
  - id: 7
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.4, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.2, 0, 1.8]
  - id: 8
    shape: {size: [0.09, 0.09, 0.09], exponents: [1.4, 1.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0, 0, 1.8]
  - id: 9
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.2, 0, 1.8]
  - id: 10
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.5, 0.5]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.4, 0, 1.8]
  - id: 11
    shape: {size: [0.09, 0.09, 0.09], exponents: [1.4, 1.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.4, 0, 1.6]
  - id: 12
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.2, 0, 1.6]
  - id: 13
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.5, 0.5]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0, 0, 1.6]
  - id: 14
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 0.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.2, 0, 1.6]
  - id: 15
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.4, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.4, 0, 1.6]
  - id: 16
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.5, 0.5]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.4, 0, 1.4]
  - id: 17
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 0.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.2, 0, 1.4]
  - id: 18
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.4, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0, 0, 1.4]
  - id: 19
    shape: {size: [0.09, 0.09, 0.09], exponents: [1.4, 1.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.2, 0, 1.4]
  - id: 20
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.4, 0, 1.4]
  - id: 21
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.4, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.4, 0, 1.2]
  - id: 22
    shape: {size: [0.09, 0.09, 0.09], exponents: [1.4, 1.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [-0.2, 0, 1.2]
  - id: 23
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0, 0, 1.2]
  - id: 24
    shape: {size: [0.09, 0.09, 0.09], exponents: [0.5, 0.5]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.2, 0, 1.2]
  - id: 25
    shape: {size: [0.09, 0.09, 0.09], exponents: [1, 0.4]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.01]}
    modes: 6
    mesh: {vertices: 26}
    position: [0.4, 0, 1.2]
constraints:
  - {type: point_to_point, a: 1, point_a: [0.1, 0, 0], b: 2, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 2, point_a: [0.1, 0, 0], b: 3, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 3, point_a: [0.1, 0, 0], b: 4, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 4, point_a: [0.1, 0, 0], b: 5, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 6, point_a: [0.1, 0, 0], b: 7, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 7, point_a: [0.1, 0, 0], b: 8, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 8, point_a: [0.1, 0, 0], b: 9, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 9, point_a: [0.1, 0, 0], b: 10, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 11, point_a: [0.1, 0, 0], b: 12, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 12, point_a: [0.1, 0, 0], b: 13, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 13, point_a: [0.1, 0, 0], b: 14, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 14, point_a: [0.1, 0, 0], b: 15, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 16, point_a: [0.1, 0, 0], b: 17, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 17, point_a: [0.1, 0, 0], b: 18, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 18, point_a: [0.1, 0, 0], b: 19, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 19, point_a: [0.1, 0, 0], b: 20, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 21, point_a: [0.1, 0, 0], b: 22, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 22, point_a: [0.1, 0, 0], b: 23, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 23, point_a: [0.1, 0, 0], b: 24, point_b: [-0.1, 0, 0], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 24, point_a: [0.1, 0, 0], b: 25, point_b: [-0.1, 0, 0], stiffness: 5000}
  - {type: point_to_point, a: 1, point_a: [0, 0, -0.1], b: 6, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 2, point_a: [0, 0, -0.1], b: 7, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 3, point_a: [0, 0, -0.1], b: 8, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 4, point_a: [0, 0, -0.1], b: 9, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 5, point_a: [0, 0, -0.1], b: 10, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 6, point_a: [0, 0, -0.1], b: 11, point_b: [0, 0, 0.1], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 7, point_a: [0, 0, -0.1], b: 12, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 8, point_a: [0, 0, -0.1], b: 13, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 9, point_a: [0, 0, -0.1], b: 14, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 10, point_a: [0, 0, -0.1], b: 15, point_b: [0, 0, 0.1], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 11, point_a: [0, 0, -0.1], b: 16, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 12, point_a: [0, 0, -0.1], b: 17, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 13, point_a: [0, 0, -0.1], b: 18, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 14, point_a: [0, 0, -0.1], b: 19, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 15, point_a: [0, 0, -0.1], b: 20, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 16, point_a: [0, 0, -0.1], b: 21, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 17, point_a: [0, 0, -0.1], b: 22, point_b: [0, 0, 0.1], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 18, point_a: [0, 0, -0.1], b: 23, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_to_point, a: 19, point_a: [0, 0, -0.1], b: 24, point_b: [0, 0, 0.1], stiffness: 5000, delete_at_step: 1500}
  - {type: point_to_point, a: 20, point_a: [0, 0, -0.1], b: 25, point_b: [0, 0, 0.1], stiffness: 5000}
  - {type: point_position, a: 1, point_a: [0, 0, 0.1], target: [-0.4, 0, 2.1], stiffness: 30000}
  - {type: point_position, a: 5, point_a: [0, 0, 0.1], target: [0.4, 0, 2.1], stiffness: 30000}
