id: syn-2821
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+knee_raised_l+knee_raised_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1755085377874701, volume: 0.10283191558091956, height: 0.8345959595959597}
- {id: 1, label: LEG_B, length: 0.2706898309962064, volume: 0.2585334338322386, height: 0.2311975890985325}
- {id: 2, label: BODY, length: 0.083714142145306, volume: 0.1853128028426833, height: 0.5939542483660132}
- {id: 3, label: HEAD, length: 0.07812303860754596, volume: 0.1108000430709594, height: 0.775390625}
- {id: 4, label: LEG_A, length: 0.23218799071467827, volume: 0.24539679121352426,
  height: 0.3921394799054372}
- {id: 5, label: ARM_A, length: 0.15977645974879334, volume: 0.09712501345967481,
  height: 0.6695402298850575}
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
