id: syn-1360
topology: ARM*2+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025144038939903572, volume: 0.0005445881552076242,
  height: 0.5344444444444444}
- {id: 1, label: ARM_B, length: 0.1791397769048851, volume: 0.09121851599727707, height: 0.7203065134099619}
- {id: 2, label: LEG_B, length: 0.26994920420041985, volume: 0.2698434309053778, height: 0.2745893719806763}
- {id: 3, label: BODY_ARM, length: 0.07626019570490757, volume: 0.16201497617426824,
  height: 0.6726984126984127}
- {id: 4, label: LEG_A, length: 0.25498715647059006, volume: 0.244928522804629, height: 0.2742995169082125}
- {id: 5, label: BODY, length: 0.01949278383132785, volume: 0.017699115044247787,
  height: 0.7799999999999999}
- {id: 6, label: HEAD_UPARM, length: 0.08852311255189266, volume: 0.13859768550034038,
  height: 0.8999999999999999}
- {id: 7, label: ARM_A, length: 0.08650373139607341, volume: 0.07515316541865215,
  height: 0.7238095238095239}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
