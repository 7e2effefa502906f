id: syn-2069
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.24765989977493263, volume: 0.10229293401965373,
  height: 0.7418339236521054}
- {id: 1, label: BODY, length: 0.10925209039437654, volume: 0.22096396817969113, height: 0.6565656565656566}
- {id: 2, label: HEAD, length: 0.10283913473387994, volume: 0.1169864295741694, height: 0.8953399541634834}
- {id: 3, label: BODY_LEGS, length: 0.2705443716278896, volume: 0.37753860552175944,
  height: 0.2608946608946608}
- {id: 4, label: LEG_A, length: 0.26970450346892144, volume: 0.18221806270472626,
  height: 0.7236652236652237}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
