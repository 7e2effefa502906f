id: syn-1350
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1931487736845242, volume: 0.11440072717828854, height: 0.7023492063492064}
- {id: 1, label: HEAD, length: 0.07031688353759094, volume: 0.10193481366056358, height: 0.9262962962962963}
- {id: 2, label: BODY, length: 0.0998106881124801, volume: 0.22763277496429038, height: 0.7200000000000001}
- {id: 3, label: ARM_A, length: 0.13409643478457856, volume: 0.08518374237112064,
  height: 0.8284444444444445}
- {id: 4, label: LEG_B, length: 0.2569315118761125, volume: 0.2450331125827815, height: 0.28731481481481486}
- {id: 5, label: LEG_A, length: 0.24569570800471366, volume: 0.22581482924295548,
  height: 0.27564814814814814}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
