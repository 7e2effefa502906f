id: syn-0596
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.11075672553549477, volume: 0.10787746170678338,
  height: 0.7205882352941175}
- {id: 1, label: LEG_B, length: 0.2842058627262774, volume: 0.21849015317286657, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.10087776639053529, volume: 0.15087527352297594, height: 0.6605902777777778}
- {id: 3, label: HEAD_UPARM, length: 0.10062386105439988, volume: 0.18555798687089717,
  height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.29277905875779786, volume: 0.2389496717724289, height: 0.2672839506172839}
- {id: 5, label: ARM_A, length: 0.11075672553549479, volume: 0.09824945295404815,
  height: 0.7205882352941175}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
