id: syn-3795
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1350
nodes:
- {id: 0, label: ARM_A, length: 0.19674378908197707, volume: 0.10241196956017025,
  height: 0.6731731731731733}
- {id: 1, label: BODY_LEGS, length: 0.19979901912048656, volume: 0.44576293047852444,
  height: 0.6283783783783784}
- {id: 2, label: HEAD_UPARM, length: 0.09949842463037029, volume: 0.154004901328518,
  height: 0.9054054054054054}
- {id: 3, label: LEG_A, length: 0.2581291340872795, volume: 0.15207016638720494, height: 0.19950213371265998}
- {id: 4, label: LEG_B, length: 0.24582963307988648, volume: 0.14575003224558236,
  height: 0.2056245434623813}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
