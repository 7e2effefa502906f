id: syn-4461
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 195
nodes:
- {id: 0, label: LOWARM_A, length: 0.1212311451428798, volume: 0.0873761309780267,
  height: 0.5727513227513227}
- {id: 1, label: LOWBODY, length: 0.022709903596163164, volume: 0.024041361482119772,
  height: 0.5720164609053497}
- {id: 2, label: LEG_B, length: 0.24702051775034767, volume: 0.22343817320120632,
  height: 0.26264436479490244}
- {id: 3, label: BODY, length: 0.042254326159507444, volume: 0.039551917277035754,
  height: 0.6296296296296297}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.1723941261670539, volume: 0.2716070659198621,
  height: 0.8416666666666667}
- {id: 5, label: LEG_A, length: 0.2776235309353906, volume: 0.2525635501938819, height: 0.24585537918871264}
- {id: 6, label: ARM_A, length: 0.11676645024865745, volume: 0.10142180094786726,
  height: 0.5846560846560847}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
