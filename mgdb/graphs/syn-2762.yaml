id: syn-2762
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19424611033873332, volume: 0.11049782401019, height: 0.8376984126984127}
- {id: 1, label: LEG_B, length: 0.23915201087103888, volume: 0.25612992251353356,
  height: 0.27050264550264547}
- {id: 2, label: LOWBODY, length: 0.06530399623069891, volume: 0.16739199660333298,
  height: 0.6731150793650794}
- {id: 3, label: LEG_A, length: 0.2391520108710388, volume: 0.25358242224816896, height: 0.27050264550264547}
- {id: 4, label: HEAD, length: 0.07792752487272724, volume: 0.11060396985458018, height: 0.8988095238095238}
- {id: 5, label: BODY, length: 0.012081419238114054, volume: 0.02250291901072073,
  height: 0.7843915343915345}
- {id: 6, label: ARM_A, length: 0.14788243220308556, volume: 0.0766372996497187, height: 0.7576530612244897}
- {id: 7, label: UNLABELED, length: 0.024254495374563263, volume: 0.002653646109754803,
  height: 0.65}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
