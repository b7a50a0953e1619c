# The load-leveling experiment's steady variant (launch_scripts/balance_experiment.sh): 30 like
# objects as in balance_30.yaml, but resting apart on the floor (no object-object contacts, no
# bouncing: drag damps the settling), so that an object's cost per step does not jump with
# collisions; rigid, and sampled at 60002 surface points, each tested against the floor every
# step, so that the work of ten objects is several ms per step, large against the scheduling
# noise of a shared machine (about 0.45 ms per object per step here). Rigid, because the modes'
# shapes at that many samples (75 modes: 11 MB per object) made the cost a matter of memory
# bandwidth, which the other processes of the machine share: the same ten objects cost 6 to 11
# ms of CPU time from one minute to the next; 1.4 MB of samples per object keep it within 2 %.
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
drag: {linear: 2.0, angular: 2.0}
bounds: {min: [-10, -10, -1], max: [10, 10, 10]}
objects:
  - id: 1
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-1.50, -1.20, 0.12]
  - id: 2
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.90, -1.20, 0.12]
  - id: 3
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.30, -1.20, 0.12]
  - id: 4
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.30, -1.20, 0.12]
  - id: 5
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.90, -1.20, 0.12]
  - id: 6
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [1.50, -1.20, 0.12]
  - id: 7
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-1.50, -0.60, 0.12]
  - id: 8
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.90, -0.60, 0.12]
  - id: 9
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.30, -0.60, 0.12]
  - id: 10
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.30, -0.60, 0.12]
  - id: 11
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.90, -0.60, 0.12]
  - id: 12
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [1.50, -0.60, 0.12]
  - id: 13
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-1.50, 0.00, 0.12]
  - id: 14
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.90, 0.00, 0.12]
  - id: 15
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.30, 0.00, 0.12]
  - id: 16
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.30, 0.00, 0.12]
  - id: 17
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.90, 0.00, 0.12]
  - id: 18
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [1.50, 0.00, 0.12]
  - id: 19
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-1.50, 0.60, 0.12]
  - id: 20
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.90, 0.60, 0.12]
  - id: 21
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.30, 0.60, 0.12]
  - id: 22
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.30, 0.60, 0.12]
  - id: 23
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.90, 0.60, 0.12]
  - id: 24
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [1.50, 0.60, 0.12]
  - id: 25
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-1.50, 1.20, 0.12]
  - id: 26
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.90, 1.20, 0.12]
  - id: 27
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [-0.30, 1.20, 0.12]
  - id: 28
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.30, 1.20, 0.12]
  - id: 29
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [0.90, 1.20, 0.12]
  - id: 30
    shape: {size: [0.1, 0.1, 0.12], exponents: [1, 1]}
    material: {density: 1000, youngs_modulus: 200000, poisson_ratio: 0.3, damping: [0, 0.002]}
    modes: 0
    mesh: {vertices: 60002}
    position: [1.50, 1.20, 0.12]
