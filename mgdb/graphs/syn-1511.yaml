id: syn-1511
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.23706528635061871, volume: 0.19547270306258324,
  height: 0.24149776709034698}
- {id: 1, label: ARM_B, length: 0.19455191409407827, volume: 0.15246338215712385,
  height: 0.6868268434134216}
- {id: 2, label: BODY, length: 0.07928218360610033, volume: 0.19147802929427432, height: 0.6329743164871582}
- {id: 3, label: UNLABELED, length: 0.013183587415406537, volume: 0.005858854860186418,
  height: 0.7605633802816902}
- {id: 4, label: HEAD, length: 0.08052513995015519, volume: 0.11344873501997337, height: 0.8873239436619719}
- {id: 5, label: LEG_A, length: 0.2349544907810053, volume: 0.24327563249001333, height: 0.28553137003841234}
- {id: 6, label: ARM_A, length: 0.16043739780263555, volume: 0.09800266311584555,
  height: 0.8127589063794531}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
