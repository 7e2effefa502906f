id: syn-4611
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_A, length: 0.23596332110148951, volume: 0.14890791027154665,
  height: 0.21442307692307694}
- {id: 1, label: LOWARM_A, length: 0.11592993456971933, volume: 0.086629279811098,
  height: 0.6036764705882353}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.12184798023774417, volume: 0.25398465171192447,
  height: 0.89375}
- {id: 3, label: LEG_B, length: 0.2213090661205811, volume: 0.1354043683589138, height: 0.2134615384615385}
- {id: 4, label: BODY_LEGS, length: 0.08471715412041657, volume: 0.17148760330578514,
  height: 0.54375}
- {id: 5, label: BODY, length: 0.07727564160490291, volume: 0.11680932703659977, height: 0.7125}
- {id: 6, label: ARM_A, length: 0.14295690224514654, volume: 0.08677685950413223,
  height: 0.7017045454545454}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]
