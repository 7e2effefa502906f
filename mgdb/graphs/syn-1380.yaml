id: syn-1380
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1826748244722017, volume: 0.4957916885849553,
  height: 0.5791467304625199}
- {id: 1, label: LEG_B, length: 0.1707138401675789, volume: 0.09100473435034193, height: 0.17894736842105263}
- {id: 2, label: LEG_A, length: 0.18243310468617036, volume: 0.10507627564439768,
  height: 0.1618819776714514}
- {id: 3, label: ARM_B, length: 0.1863399117343048, volume: 0.09718569174118884, height: 0.8225619195046441}
- {id: 4, label: HEAD, length: 0.0903561404604121, volume: 0.10533929510783799, height: 0.9009046052631577}
- {id: 5, label: ARM_A, length: 0.18748217847933202, volume: 0.10560231457127826,
  height: 0.8327352472089314}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
