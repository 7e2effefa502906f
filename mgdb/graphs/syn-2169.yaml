id: syn-2169
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23016189603120615, volume: 0.21217873831775702,
  height: 0.27069031273836763}
- {id: 1, label: LOWBODY, length: 0.06410561273966466, volume: 0.13244742990654207,
  height: 0.6439393939393939}
- {id: 2, label: ARM_B, length: 0.11868514876073262, volume: 0.10725759345794393,
  height: 0.7888755980861242}
- {id: 3, label: LOWBODY, length: 0.018189518281909085, volume: 0.017158294392523366,
  height: 0.7368421052631579}
- {id: 4, label: LEG_A, length: 0.22770398547828066, volume: 0.23992406542056077,
  height: 0.3224780701754386}
- {id: 5, label: LOWBODY, length: 0.0862101450871214, volume: 0.04315128504672897,
  height: 0.672423245614035}
- {id: 6, label: BODY, length: 0.01942502560862353, volume: 0.011682242990654207,
  height: 0.7839912280701754}
- {id: 7, label: UNLABELED, length: 0.04517641358297617, volume: 0.009856892523364486,
  height: 0.7066885964912281}
- {id: 8, label: HEAD, length: 0.07324551117916502, volume: 0.13770443925233644, height: 0.9073099415204677}
- {id: 9, label: ARM_A, length: 0.11709674325032064, volume: 0.08863901869158879,
  height: 0.750657894736842}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
