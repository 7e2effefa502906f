id: syn-4481
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 915
nodes:
- {id: 0, label: LEG_A, length: 0.14719143034176574, volume: 0.09772250040381199,
  height: 0.299}
- {id: 1, label: UNLABELED, length: 0.04911220914864645, volume: 0.009529962849297368,
  height: 0.13}
- {id: 2, label: LEG_B, length: 0.029524567911883633, volume: 0.027943789371668554,
  height: 0.07999999999999999}
- {id: 3, label: LEG_A, length: 0.04099874249348081, volume: 0.030124374091423038,
  height: 0.05999999999999997}
- {id: 4, label: LEG_B, length: 0.1490148903617209, volume: 0.0938459053464707, height: 0.29799999999999993}
- {id: 5, label: BODY_LEGS, length: 0.1511050576126092, volume: 0.3187691810692942,
  height: 0.6619047619047618}
- {id: 6, label: ARM_B, length: 0.13125070914491327, volume: 0.09651106444839283,
  height: 0.6929411764705882}
- {id: 7, label: BODY, length: 0.02616385998545215, volume: 0.020109836859958007,
  height: 0.825}
- {id: 8, label: ARM_A, length: 0.15307371473673795, volume: 0.10523340332741077,
  height: 0.7217391304347827}
- {id: 9, label: HEAD_UPARMS_BODY, length: 0.12256481826278996, volume: 0.20020998223227265,
  height: 0.9333333333333333}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
