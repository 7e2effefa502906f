id: syn-3656
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.23771807711648657, volume: 0.22743997505456812,
  height: 0.45440297776471733}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11942314234297147, volume: 0.2122232616152167,
  height: 0.8795180722891567}
- {id: 2, label: BODY_ARM, length: 0.08707158378756338, volume: 0.1703772996570003,
  height: 0.6741633199464525}
- {id: 3, label: LEG_A, length: 0.29247427010809074, volume: 0.28244465232304333,
  height: 0.2725517454433117}
- {id: 4, label: ARM_A, length: 0.229983963114993, volume: 0.1067664483941378, height: 0.8681211331813743}
- {id: 5, label: UNLABELED, length: 0.015923312294774294, volume: 0.0002494543186778921,
  height: 0.9036144578313253}
- {id: 6, label: UNLABELED, length: 0.01740565123512033, volume: 0.0004989086373557842,
  height: 0.8945783132530122}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
