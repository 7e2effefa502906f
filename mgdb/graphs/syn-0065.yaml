id: syn-0065
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23729857072946275, volume: 0.23763930309213624,
  height: 0.21704903283850652}
- {id: 1, label: ARM_B, length: 0.15492948842961676, volume: 0.07753884790456758,
  height: 0.8121367521367521}
- {id: 2, label: LOWBODY, length: 0.07638437831870451, volume: 0.20169518129022132,
  height: 0.5378917378917379}
- {id: 3, label: UNLABELED, length: 0.019902497605125226, volume: 0.0009417673834562863,
  height: 0.9807692307692306}
- {id: 4, label: UNLABELED, length: 0.018515416008587922, volume: 0.0007848061528802387,
  height: 0.9455128205128205}
- {id: 5, label: LEG_A, length: 0.22804763326884095, volume: 0.24752786061842727,
  height: 0.2354810431733508}
- {id: 6, label: BODY, length: 0.015526653360440252, volume: 0.020404959974886203,
  height: 0.6438746438746439}
- {id: 7, label: ARM_A, length: 0.169866361073589, volume: 0.1002982263380945, height: 0.7214854111405836}
- {id: 8, label: HEAD, length: 0.07952900120563257, volume: 0.1131690472453304, height: 0.7552706552706553}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 6]
- [1, 8]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [6, 7]
- [6, 8]
