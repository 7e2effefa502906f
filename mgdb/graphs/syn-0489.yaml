id: syn-0489
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.28294133451287873, volume: 0.24009525871400736,
  height: 0.8902475845410628}
- {id: 1, label: BODY, length: 0.0900400209296279, volume: 0.20610521757956268, height: 0.6746961805555557}
- {id: 2, label: LEG_B, length: 0.2372993959775406, volume: 0.23717254817059968, height: 0.27901234567901223}
- {id: 3, label: ARM_A, length: 0.1403208592223363, volume: 0.10283611171249188, height: 0.9054608585858587}
- {id: 4, label: LEG_A, length: 0.2493983893576164, volume: 0.21379086382333837, height: 0.27209595959595956}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
