# mass-conserving cavitation on a 360 deg film with no oil supply (its
# sides at the cavitation pressure): no steady film exists (reynolds.md J6)
name: unfed plain journal
bearing:
  type: fixed
  geometry: plain
  journal_radius: 50 mm
  length: 100 mm
  clearance: 100 um
lubricant:
  name: constant viscosity oil
  viscosity: {model: constant, mu: 0.02 Pa s}
  density: 860 kg/m^3
operating:
  speed: 3000 rpm
  load: [0, -5 kN]
  rotation: ccw
model:
  level: hd
  cavitation: jfo
  cavitation_pressure: 0 Pa
mesh: {circumferential: 72, axial: 24}
