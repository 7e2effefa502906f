id: syn-1139
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25132371327457637, volume: 0.20827034237438863,
  height: 0.44789383978573183}
- {id: 1, label: HEAD_UPARM, length: 0.12121590827382436, volume: 0.20302356602934638,
  height: 0.8848848848848848}
- {id: 2, label: BODY_ARM, length: 0.07735562562835359, volume: 0.17136505113383727,
  height: 0.6756756756756757}
- {id: 3, label: LEG_A, length: 0.3088622695080063, volume: 0.29337483325922636, height: 0.2847421889975081}
- {id: 4, label: ARM_A, length: 0.18806447921060485, volume: 0.1200533570475767, height: 0.7066874566874566}
- {id: 5, label: UNLABELED, length: 0.024738771774419254, volume: 0.0007114273010226768,
  height: 0.5337837837837838}
- {id: 6, label: UNLABELED, length: 0.028439232330215364, volume: 0.0032014228546020456,
  height: 0.5270270270270271}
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
