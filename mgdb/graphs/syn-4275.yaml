id: syn-4275
topology: ARM+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 660
nodes:
- {id: 0, label: LOWARM_A, length: 0.15309730995510792, volume: 0.11671190383869716,
  height: 0.5556060606060605}
- {id: 1, label: LEG_B, length: 0.20618392472405142, volume: 0.11554866227219852,
  height: 0.21657657657657658}
- {id: 2, label: LEG_A, length: 0.048977617385917355, volume: 0.06617552022747834,
  height: 0.49476190476190474}
- {id: 3, label: HEAD_UPARM, length: 0.08795162277580844, volume: 0.14992891301538064,
  height: 0.8994444444444444}
- {id: 4, label: BODY_UPARM, length: 0.10724706476126611, volume: 0.22373012795657232,
  height: 0.6726543209876542}
- {id: 5, label: LEG_A, length: 0.24242782876878505, volume: 0.2215328938865193, height: 0.26087301587301587}
- {id: 6, label: ARM_A, length: 0.1541146316290635, volume: 0.10637197880315367, height: 0.7324444444444445}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
