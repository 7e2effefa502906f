id: syn-4551
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.15588339187563838, volume: 0.09884996927398824,
  height: 0.7419117647058824}
- {id: 1, label: LEG_B, length: 0.2983085873539666, volume: 0.21174611535422702, height: 0.2729166666666667}
- {id: 2, label: BODY_ARM, length: 0.11876872915917458, volume: 0.22746027565621982,
  height: 0.6758169934640523}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12063983712269097, volume: 0.2228952681941884,
  height: 0.8897058823529412}
- {id: 4, label: LEG_A, length: 0.3063994544885295, volume: 0.23904837152137653, height: 0.2740196078431373}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
