id: syn-3476
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16871962606311813, volume: 0.10398123646860719,
  height: 0.7259770114942529}
- {id: 1, label: BODY, length: 0.04764667032713257, volume: 0.06789752225162378, height: 0.6928395061728394}
- {id: 2, label: HEAD_UPARM, length: 0.10520237485160264, volume: 0.17656964156843882,
  height: 0.8733333333333332}
- {id: 3, label: LEG_B, length: 0.273811943364416, volume: 0.2578782776040414, height: 0.26202898550724635}
- {id: 4, label: LOWBODY, length: 0.04461769204841408, volume: 0.08124849651190763,
  height: 0.5743209876543209}
- {id: 5, label: LEG_A, length: 0.2508146015157418, volume: 0.22263651671878762, height: 0.266376811594203}
- {id: 6, label: ARM_A, length: 0.10918709182957483, volume: 0.08978830887659371,
  height: 0.6708641975308641}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
