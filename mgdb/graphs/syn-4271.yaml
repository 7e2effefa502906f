id: syn-4271
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.10788970130275811, volume: 0.08418837148118916,
  height: 0.7447447447447447}
- {id: 1, label: BODY, length: 0.03176208136164417, volume: 0.040515653775322284,
  height: 0.8189189189189189}
- {id: 2, label: BODY_LEGS, length: 0.14114020836298877, volume: 0.3167587476979742,
  height: 0.6423013923013923}
- {id: 3, label: LEG_B, length: 0.23633259458781955, volume: 0.16890292028413573,
  height: 0.25106685633001424}
- {id: 4, label: LEG_A, length: 0.2448895545143062, volume: 0.154301499605367, height: 0.23750000000000002}
- {id: 5, label: HEAD_UPARM, length: 0.0807364204524181, volume: 0.15495922125756378,
  height: 0.9249249249249248}
- {id: 6, label: ARM_A, length: 0.15724943941806507, volume: 0.08037358589844777,
  height: 0.7214714714714714}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
