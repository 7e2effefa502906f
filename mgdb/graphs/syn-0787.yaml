id: syn-0787
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.20607516782598065, volume: 0.10105192479856757,
  height: 0.8777233115468411}
- {id: 1, label: LEG_B, length: 0.2638006290331512, volume: 0.24686660698299012, height: 0.26666666666666655}
- {id: 2, label: BODY, length: 0.016050416352226007, volume: 0.018240823634735896,
  height: 0.7669753086419754}
- {id: 3, label: HEAD_UPARM, length: 0.08707609957000105, volume: 0.17088182632050133,
  height: 0.8955439814814815}
- {id: 4, label: LOWBODY, length: 0.08553497001261683, volume: 0.16506266786034016,
  height: 0.6527777777777778}
- {id: 5, label: LEG_A, length: 0.2536079955406561, volume: 0.2186660698299015, height: 0.2777777777777778}
- {id: 6, label: ARM_A, length: 0.08785472166536797, volume: 0.07923008057296328,
  height: 0.7118055555555555}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
