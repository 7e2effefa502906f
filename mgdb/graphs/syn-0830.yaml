id: syn-0830
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2483250700959846, volume: 0.22511336644353275, height: 0.4109285341679708}
- {id: 1, label: ARM_A, length: 0.147112721075816, volume: 0.11347441157417404, height: 0.7400768245838668}
- {id: 2, label: BODY, length: 0.09378133718995321, volume: 0.1875404880155474, height: 0.710680751173709}
- {id: 3, label: HEAD_UPARM, length: 0.22285123754016606, volume: 0.2169077952925934,
  height: 0.9491392801251954}
- {id: 4, label: LEG_A, length: 0.2879296340980802, volume: 0.25696393867415246, height: 0.2707022275496952}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
