id: syn-0873
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026696196481465612, volume: 0.001555075593952484,
  height: 0.9767441860465116}
- {id: 1, label: ARM_A, length: 0.1906728832942147, volume: 0.10833693304535637, height: 0.80799045915325}
- {id: 2, label: UNLABELED, length: 0.029933132237036794, volume: 0.001555075593952484,
  height: 0.9558139534883721}
- {id: 3, label: BODY_ARM, length: 0.10215106015197821, volume: 0.24786177105831533,
  height: 0.563953488372093}
- {id: 4, label: LEG_B, length: 0.2661978308916452, volume: 0.22712742980561554, height: 0.23265267536396297}
- {id: 5, label: HEAD_UPARM, length: 0.10363349298527727, volume: 0.2004319654427646,
  height: 0.7555859553123575}
- {id: 6, label: LEG_A, length: 0.2807154039583822, volume: 0.2131317494600432, height: 0.21705426356589144}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
