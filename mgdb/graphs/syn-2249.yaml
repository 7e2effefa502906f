id: syn-2249
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.029281497447182555, volume: 0.0030397446614484386,
  height: 0.9171304885590601}
- {id: 1, label: ARM_B, length: 0.14112196514107922, volume: 0.09400410365529296,
  height: 0.8675015460729747}
- {id: 2, label: UNLABELED, length: 0.01955097784765008, volume: 0.0011399042480431643,
  height: 0.9166666666666666}
- {id: 3, label: LEG_B, length: 0.2084438801219852, volume: 0.24659928566000455, height: 0.2683982683982684}
- {id: 4, label: BODY, length: 0.06491551029354466, volume: 0.03457709552397598, height: 0.7727272727272727}
- {id: 5, label: LOWBODY, length: 0.05753198270243773, volume: 0.1572307926134205,
  height: 0.6632034632034631}
- {id: 6, label: HEAD, length: 0.08075586588822324, volume: 0.13154495022418117, height: 0.894736842105263}
- {id: 7, label: LEG_A, length: 0.2084438801219852, volume: 0.23527623679610912, height: 0.2683982683982684}
- {id: 8, label: ARM_A, length: 0.14112196514107922, volume: 0.09248423132456873,
  height: 0.8675015460729745}
- {id: 9, label: UNLABELED, length: 0.01955097784765008, volume: 0.0012158978645793754,
  height: 0.9166666666666666}
- {id: 10, label: UNLABELED, length: 0.02928149744718257, volume: 0.0028877574283760164,
  height: 0.9171304885590601}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
