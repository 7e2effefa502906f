id: syn-4192
topology: ARM*2+BODY+HEAD+LEG*2/c0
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
- {id: 0, label: ARM_A, length: 0.15483548674059838, volume: 0.10897435897435898,
  height: 0.6219558599695587}
- {id: 1, label: BODY, length: 0.029005336882217757, volume: 0.029102564102564104,
  height: 0.7716894977168949}
- {id: 2, label: HEAD, length: 0.10362186093211427, volume: 0.12153846153846154, height: 0.8972602739726027}
- {id: 3, label: ARM_B, length: 0.1450810128656031, volume: 0.08705128205128206, height: 0.6768368617683685}
- {id: 4, label: LOWBODY, length: 0.1398602830527875, volume: 0.2874358974358974,
  height: 0.6100456621004566}
- {id: 5, label: LEG_A, length: 0.2035277239125427, volume: 0.19230769230769232, height: 0.2775077330976579}
- {id: 6, label: LEG_B, length: 0.22406829561413646, volume: 0.17358974358974358,
  height: 0.23972602739726023}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
