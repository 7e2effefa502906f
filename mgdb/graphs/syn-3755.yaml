id: syn-3755
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.11875219268599194, volume: 0.08259212198221093,
  height: 0.6686274509803922}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11351068774384519, volume: 0.1966963151207116,
  height: 0.8750000000000001}
- {id: 2, label: UNLABELED, length: 0.018157105735843025, volume: 0.006099110546378654,
  height: 0.7333333333333333}
- {id: 3, label: LEG_B, length: 0.2672874695333723, volume: 0.25349428208386277, height: 0.30170940170940175}
- {id: 4, label: BODY, length: 0.042304541824294314, volume: 0.0923761118170267, height: 0.6666666666666666}
- {id: 5, label: ARM_A, length: 0.17129607592690896, volume: 0.12312579415501908,
  height: 0.6888888888888888}
- {id: 6, label: LEG_A, length: 0.2686919265497442, volume: 0.24561626429479036, height: 0.2929166666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
