id: syn-2393
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.027210461011266583, volume: 0.0014215172826574892,
  height: 0.9588744588744588}
- {id: 1, label: ARM_B, length: 0.17143014243221844, volume: 0.10489301212030525,
  height: 0.8929618768328446}
- {id: 2, label: UNLABELED, length: 0.02134482082505255, volume: 0.0008229836899595989,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.23800802308563498, volume: 0.2477180906778393, height: 0.2683982683982684}
- {id: 4, label: BODY, length: 0.07442454917547758, volume: 0.16631752207092623, height: 0.6636363636363636}
- {id: 5, label: HEAD, length: 0.08969474921926748, volume: 0.14596737991919795, height: 0.9007936507936507}
- {id: 6, label: LEG_A, length: 0.23800802308563498, volume: 0.2211581625018704, height: 0.2683982683982684}
- {id: 7, label: ARM_A, length: 0.1398792311654474, volume: 0.11170133173724374, height: 0.6842532467532467}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
