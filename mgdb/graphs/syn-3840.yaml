id: syn-3840
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2700
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2700
nodes:
- {id: 0, label: LOWARM_A, length: 0.07672027135397784, volume: 0.07381615598885792,
  height: 0.5960925039872407}
- {id: 1, label: LEG_B, length: 0.24531214270410048, volume: 0.14839199797417066,
  height: 0.21165413533834584}
- {id: 2, label: BODY, length: 0.06480605352550826, volume: 0.0962268928842745, height: 0.6899122807017544}
- {id: 3, label: BODY_LEGS, length: 0.10049204367151322, volume: 0.21359837933654088,
  height: 0.5266081871345029}
- {id: 4, label: LEG_A, length: 0.24909892487736374, volume: 0.1392757660167131, height: 0.20577485380116955}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.13022963569857673, volume: 0.2494302355026589,
  height: 0.875}
- {id: 6, label: ARM_A, length: 0.13334092816895976, volume: 0.07926057229678399,
  height: 0.6606648199445981}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
