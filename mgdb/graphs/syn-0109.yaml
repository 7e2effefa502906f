id: syn-0109
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2532381923778529, volume: 0.2284889024019459, height: 0.29308005427408407}
- {id: 1, label: LOWBODY, length: 0.0971249327870738, volume: 0.22164791730009123,
  height: 0.7313432835820894}
- {id: 2, label: LEG_A, length: 0.2642572958877542, volume: 0.23578595317725756, height: 0.2995024875621889}
- {id: 3, label: ARM_B, length: 0.17390993823440876, volume: 0.11006384919428398,
  height: 0.8794489092996557}
- {id: 4, label: BODY, length: 0.03524165808399363, volume: 0.054879902705989664,
  height: 0.8880597014925372}
- {id: 5, label: HEAD, length: 0.025823293395349403, volume: 0.08543630282760718,
  height: 0.9626865671641791}
- {id: 6, label: ARM_A, length: 0.1504046892335672, volume: 0.06369717239282457, height: 0.894278606965174}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
