id: syn-3846
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.15801684471282268, volume: 0.10085836909871243,
  height: 0.7322654462242563}
- {id: 1, label: LEG_A, length: 0.19233910854287414, volume: 0.09391567785912647,
  height: 0.16044142614601006}
- {id: 2, label: LEG_B, length: 0.17834543990899496, volume: 0.08381721787427417,
  height: 0.2039473684210526}
- {id: 3, label: BODY_LEGS, length: 0.2284509858107193, volume: 0.4459732390810401,
  height: 0.5723684210526314}
- {id: 4, label: BODY, length: 0.02145706955873337, volume: 0.014264074728603887,
  height: 0.8092105263157895}
- {id: 5, label: HEAD_UPARM, length: 0.10137098184026477, volume: 0.17028528149457206,
  height: 0.9144736842105262}
- {id: 6, label: ARM_B, length: 0.12001956962559089, volume: 0.09088613986367079,
  height: 0.7070637119113575}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
