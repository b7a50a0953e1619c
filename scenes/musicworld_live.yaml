# MusicWorld live (launch_scripts/live.sh): the kit of scenes/musicworld.yaml (heads at 0.8 m:
# snare, tom, cymbal, bell) with three sticks: sticks 1 and 2 bound to the synthetic drummers'
# sensors 1 and 2, stick 3 to sensor 3, which the browser viewer publishes from the pointer
# through dsim bridge (--client-sensors 3). Each stick follows its sensor's pose predicted 1/30 s
# ahead; a tip predicted 1/15 s ahead inside an instrument schedules its sound.
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
bounds: {min: [-5, -5, -1], max: [5, 5, 5]}
objects:
  - id: 1
    name: snare
    instrument: snare
    shape: {size: [0.16, 0.16, 0.06], exponents: [0.2, 1.0]}
    material: {density: 700, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 242}
    fixed: true
    position: [0.0, 0.0, 0.74]
  - id: 2
    name: tom
    instrument: tom
    shape: {size: [0.14, 0.14, 0.08], exponents: [0.2, 1.0]}
    material: {density: 700, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 242}
    fixed: true
    position: [0.35, 0.1, 0.72]
  - id: 3
    name: cymbal
    instrument: cymbal
    shape: {size: [0.2, 0.2, 0.012], exponents: [0.5, 1.0]}
    material: {density: 8000, youngs_modulus: 1.0e8, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 242}
    fixed: true
    position: [-0.3, 0.15, 0.788]
  - id: 4
    name: bell
    instrument: bell
    shape: {size: [0.07, 0.07, 0.07], exponents: [1.0, 1.0]}
    material: {density: 8000, youngs_modulus: 1.0e8, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 122}
    fixed: true
    position: [0.1, 0.4, 0.73]
  - id: 5
    name: stick_1
    shape: {size: [0.015, 0.015, 0.12], exponents: [1.0, 1.0]}
    material: {density: 600, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 62}
    fixed: true
    position: [0.0, -0.2, 1.0]
  - id: 6
    name: stick_2
    shape: {size: [0.015, 0.015, 0.12], exponents: [1.0, 1.0]}
    material: {density: 600, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 62}
    fixed: true
    position: [0.2, -0.2, 1.0]
  - id: 7
    name: stick_pointer
    shape: {size: [0.015, 0.015, 0.12], exponents: [1.0, 1.0]}
    material: {density: 600, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
    modes: 0
    mesh: {vertices: 62}
    fixed: true
    position: [-0.2, -0.2, 1.0]
sensors:
  - {id: 1, object: 5}
  - {id: 2, object: 6}
  - {id: 3, object: 7}
