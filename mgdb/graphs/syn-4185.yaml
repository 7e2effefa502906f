id: syn-4185
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_A, length: 0.17617886376818814, volume: 0.10741457124435848,
  height: 0.5760077707625062}
- {id: 1, label: HEAD_UPARM, length: 0.11279265978717096, volume: 0.16866537717601546,
  height: 0.8794992175273866}
- {id: 2, label: BODY, length: 0.07964182678966818, volume: 0.14803352675693102, height: 0.648970747562297}
- {id: 3, label: ARM_B, length: 0.14259178153974178, volume: 0.09709864603481624,
  height: 0.6235595390524967}
- {id: 4, label: LEG_A, length: 0.23433224954447116, volume: 0.25570599613152806,
  height: 0.3028169014084507}
- {id: 5, label: LEG_B, length: 0.25446261857075986, volume: 0.22308188265635073,
  height: 0.28169014084507044}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
