id: syn-3920
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2490
nodes:
- {id: 0, label: LEG_A, length: 0.26421152797934416, volume: 0.267764769942826, height: 0.31250000000000006}
- {id: 1, label: LEG_B, length: 0.22217542650751032, volume: 0.24802613667301932,
  height: 0.41990846681922206}
- {id: 2, label: LOWBODY, length: 0.061629808878827595, volume: 0.13994010345766403,
  height: 0.7028985507246377}
- {id: 3, label: ARM_B, length: 0.1726190864696558, volume: 0.10726926218350122, height: 0.7037037037037036}
- {id: 4, label: BODY, length: 0.033209747444227715, volume: 0.042199836645793624,
  height: 0.7990338164251208}
- {id: 5, label: ARM_A, length: 0.17142764504440722, volume: 0.07936291859515382,
  height: 0.8104669887278583}
- {id: 6, label: HEAD, length: 0.07472675767602724, volume: 0.11543697250204192, height: 0.9198872785829307}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
