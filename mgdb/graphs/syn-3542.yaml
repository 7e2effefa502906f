id: syn-3542
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16959525606053302, volume: 0.10877486410608686,
  height: 0.5674931129476584}
- {id: 1, label: HEAD, length: 0.09070305607481009, volume: 0.1275909443880294, height: 0.746943115364168}
- {id: 2, label: LEG_B, length: 0.2236566640694026, volume: 0.24108476196165105, height: 0.3335682405449847}
- {id: 3, label: BODY, length: 0.07073529240488301, volume: 0.1677916492443701, height: 0.556149732620321}
- {id: 4, label: ARM_A, length: 0.20904563514842017, volume: 0.11421062063198137,
  height: 0.822434875066454}
- {id: 5, label: LEG_A, length: 0.2362640962419512, volume: 0.2405471596678813, height: 0.22341057635175282}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
