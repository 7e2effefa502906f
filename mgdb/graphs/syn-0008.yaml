id: syn-0008
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16861118012062953, volume: 0.10215394361735824,
  height: 0.7635717909690514}
- {id: 1, label: LEG_B, length: 0.26819219457544624, volume: 0.2644916059550206, height: 0.26900933095096274}
- {id: 2, label: BODY, length: 0.07723227000378738, volume: 0.1857776369971492, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.08109242434175536, volume: 0.10912258473234084, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.24343229159069057, volume: 0.23820082356667724,
  height: 0.44661883018047405}
- {id: 5, label: ARM_A, length: 0.16143963936769087, volume: 0.10025340513145391,
  height: 0.7687038988408853}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
