# an unknown value of transient.sample_films (T17d: exact or expansion)
name: fail corpus base case
bearing:
  type: tilting_pad
  journal_radius: 49.692 mm
  length: 100 mm
  pad_clearance: 200 um
  bearing_clearance: 54 um
  pads:
    count: 2
    arc: 69 deg
    first_pivot: 90 deg
    offset: 0.5
    thickness: 12 mm
    mass: 0.72 kg
    pivot: {type: linear, stiffness: 3e7 N/m}
lubricant:
  name: ISO VG 22
  viscosity: {model: walther, nu1: 22 cSt, T1: 40 degC, nu2: 4.3 cSt, T2: 100 degC}
  density: 879 kg/m^3
  specific_heat: 1962
  conductivity: 0.132
operating:
  speed: 11 Hz
  load: [0, -700]
  rotation: ccw
  supply: {temperature: 30 degC, pressure: 0, flow_per_pad: 3.75e-4}
  journal_temperature: 43 degC
model:
  level: hd
  cavitation: reynolds
  cavitation_pressure: 0
  energy: slices
  mixing: {form: supply_flow}
mesh: {circumferential: 40, axial: 40, film: 40}
transient:
  duration: 1 s
  sample_films: interpolated
