id: syn-2297
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.08413773945978809, volume: 0.09574547351166084,
  height: 0.8098214285714285}
- {id: 1, label: LOWARM_B, length: 0.08264658787131748, volume: 0.0388197600774905,
  height: 0.9658730158730159}
- {id: 2, label: HEAD, length: 0.07383055336130506, volume: 0.022204008643171153,
  height: 0.9219047619047617}
- {id: 3, label: LEG_B, length: 0.18252211758614964, volume: 0.2300871768124581, height: 0.2646825396825397}
- {id: 4, label: HEAD, length: 0.07215412634750612, volume: 0.06437672304597274, height: 0.8357142857142857}
- {id: 5, label: BODY, length: 0.07028622646331945, volume: 0.17368303405111393, height: 0.5937499999999999}
- {id: 6, label: LOWARM_A, length: 0.08264658787131748, volume: 0.03636092690559571,
  height: 0.9658730158730158}
- {id: 7, label: LEG_A, length: 0.19380776821820372, volume: 0.22733030325609122,
  height: 0.25816326530612244}
- {id: 8, label: HEAD, length: 0.07383055336130506, volume: 0.019745175471276362,
  height: 0.9219047619047618}
- {id: 9, label: ARM_A, length: 0.08413773945978806, volume: 0.09164741822516952,
  height: 0.8098214285714285}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 9]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 8]
- [2, 4]
- [2, 6]
- [2, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [8, 9]
