id: syn-2934
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16660592970115828, volume: 0.10836268953897994,
  height: 0.7746987951807229}
- {id: 1, label: LEG_B, length: 0.26397942792576473, volume: 0.2660438045642518, height: 0.2739848282016956}
- {id: 2, label: BODY, length: 0.075423401909576, volume: 0.16403737172614488, height: 0.6874557051736359}
- {id: 3, label: HEAD, length: 0.08091743910626903, volume: 0.1169398070148568, height: 0.9029057406094968}
- {id: 4, label: LEG_A, length: 0.22815149460881745, volume: 0.23525807933833665,
  height: 0.4680460974332111}
- {id: 5, label: ARM_A, length: 0.18492230674841467, volume: 0.10935824781742993,
  height: 0.7612267250821468}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
