id: syn-3832
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2550
nodes:
- {id: 0, label: ARM_B, length: 0.12998477165449246, volume: 0.11912026442918891,
  height: 0.6592592592592593}
- {id: 1, label: LEG_B, length: 0.2739392897693273, volume: 0.235952199338927, height: 0.26277777777777783}
- {id: 2, label: BODY, length: 0.07442322600956013, volume: 0.12903635901347574, height: 0.6609523809523808}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1202912793760106, volume: 0.1853546910755149,
  height: 0.8859259259259259}
- {id: 4, label: LEG_A, length: 0.28471129660030736, volume: 0.2337909992372235, height: 0.25741496598639463}
- {id: 5, label: ARM_A, length: 0.11665013659030213, volume: 0.09674548690566998,
  height: 0.6894117647058824}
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
