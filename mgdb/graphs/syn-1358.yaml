id: syn-1358
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2908565363805906, volume: 0.24226006191950464, height: 0.27915492957746485}
- {id: 1, label: LOWARM_A, length: 0.06053560180054333, volume: 0.05043859649122807,
  height: 0.6154929577464789}
- {id: 2, label: ARM_A, length: 0.16846045498406143, volume: 0.08333333333333333,
  height: 0.7957746478873239}
- {id: 3, label: LEG_A, length: 0.2875723733462949, volume: 0.2165892672858617, height: 0.3058787507654625}
- {id: 4, label: BODY_ARM, length: 0.1124208348384001, volume: 0.2511609907120743,
  height: 0.7394366197183099}
- {id: 5, label: HEAD_UPARM, length: 0.08015419865010975, volume: 0.15621775025799794,
  height: 0.9295774647887325}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
