id: syn-4477
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.14517975253681115, volume: 0.11522265030015232,
  height: 0.6608996539792387}
- {id: 1, label: BODY_ARM, length: 0.09849256008981794, volume: 0.16091748051249888,
  height: 0.6764705882352942}
- {id: 2, label: HEAD_UPARM, length: 0.13770029273962708, volume: 0.2452289221395932,
  height: 0.8823529411764707}
- {id: 3, label: LEG_A, length: 0.317105858995372, volume: 0.2384194964608906, height: 0.2871148459383754}
- {id: 4, label: LEG_B, length: 0.30152153563837186, volume: 0.240211450586865, height: 0.2962697274031563}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
