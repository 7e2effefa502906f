id: syn-1720
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1653518076030257, volume: 0.09059534081104399, height: 0.6411764705882353}
- {id: 1, label: BODY, length: 0.01403613578102834, volume: 0.013709136228549515,
  height: 0.7045751633986929}
- {id: 2, label: HEAD, length: 0.07852118336181713, volume: 0.11513757070271306, height: 0.7999999999999999}
- {id: 3, label: LOWBODY, length: 0.07633800720181862, volume: 0.1939411369954942,
  height: 0.5946078431372549}
- {id: 4, label: LEG_B, length: 0.2445127018427327, volume: 0.2463809797718339, height: 0.24219948849104855}
- {id: 5, label: ARM_A, length: 0.16926993576165997, volume: 0.09931933659284824,
  height: 0.8332026143790849}
- {id: 6, label: LEG_A, length: 0.25197022844791755, volume: 0.240916498897517, height: 0.24424552429667523}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
