id: syn-4176
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.15387984545380584, volume: 0.12394931627148414,
  height: 0.7107142857142856}
- {id: 1, label: ARM_B, length: 0.13913333662437766, volume: 0.10437837159703928,
  height: 0.6816326530612244}
- {id: 2, label: LOWBODY, length: 0.03848886101365659, volume: 0.03500188182160332,
  height: 0.5928571428571429}
- {id: 3, label: HEAD_UPARM, length: 0.08245847726835849, volume: 0.14339480617237488,
  height: 0.9}
- {id: 4, label: UNLABELED, length: 0.014531791411533202, volume: 0.008907288922343496,
  height: 0.7857142857142857}
- {id: 5, label: BODY, length: 0.072617318565739, volume: 0.11228202233094971, height: 0.6846153846153846}
- {id: 6, label: LEG_B, length: 0.22995518655389635, volume: 0.2352277004140008, height: 0.3840816326530612}
- {id: 7, label: LEG_A, length: 0.2689351831086329, volume: 0.2368586124702045, height: 0.26063492063492055}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
