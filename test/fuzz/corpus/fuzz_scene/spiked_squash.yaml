# Three generalized, non-rigid superquadrics in object-object and object-floor collisions
# (thesis fig. 2-10): a spiked ball resting on its spikes, a soft rounded box dropped onto it
# (the squashing collision), and a flattened pillow sliding into it along the floor.
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
bounds: {min: [-5, -5, -1], max: [5, 5, 5]}
objects:
  - id: 1
    name: spiked
    shape: {size: [0.15, 0.15, 0.15], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 50000, poisson_ratio: 0.3, damping: [0, 0.005]}
    modes: 12
    mesh: {vertices: 122}
    spikes: {count: 32, height: 0.05}
    position: [0, 0, 0.21]
  - id: 2
    name: box
    shape: {size: [0.14, 0.14, 0.1], exponents: [0.5, 0.5]}
    material: {density: 1000, youngs_modulus: 50000, poisson_ratio: 0.3, damping: [0, 0.005]}
    modes: 12
    mesh: {vertices: 122}
    position: [0.02, 0, 0.75]
  - id: 3
    name: pillow
    shape: {size: [0.18, 0.12, 0.07], exponents: [1.5, 0.6]}
    material: {density: 1000, youngs_modulus: 50000, poisson_ratio: 0.3, damping: [0, 0.005]}
    modes: 12
    mesh: {vertices: 152}
    position: [-0.9, 0, 0.08]
    velocity: [1.5, 0, 0]
