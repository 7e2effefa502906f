id: syn-1986
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2559708289861915, volume: 0.0990965013456363, height: 0.7559121621621621}
- {id: 1, label: BODY, length: 0.016327902106442457, volume: 0.011341791618608228,
  height: 0.7837837837837838}
- {id: 2, label: HEAD, length: 0.10572110448282429, volume: 0.11870434448289119, height: 0.8986486486486487}
- {id: 3, label: BODY_LEGS, length: 0.3968695860171618, volume: 0.6718569780853518,
  height: 0.37252252252252255}
- {id: 4, label: ARM_A, length: 0.22511057840738002, volume: 0.09900038446751248,
  height: 0.8534628378378378}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
