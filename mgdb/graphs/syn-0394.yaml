id: syn-0394
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.16652322425424326, volume: 0.10165628323962923,
  height: 0.7181588902900378}
- {id: 1, label: LEG_B, length: 0.25400694235040633, volume: 0.22230664032821762,
  height: 0.2575690444542903}
- {id: 2, label: BODY, length: 0.1008592071099464, volume: 0.23659018386263486, height: 0.6797207043108684}
- {id: 3, label: HEAD_UPARM, length: 0.2228298047432348, volume: 0.20179304057134173,
  height: 0.9567395264116574}
- {id: 4, label: LEG_A, length: 0.25578082154216913, volume: 0.23765385199817657,
  height: 0.27413479052823303}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
