id: syn-0476
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.21076433731937982, volume: 0.10443780669938127,
  height: 0.725974025974026}
- {id: 1, label: LEG_B, length: 0.24400423318394618, volume: 0.20439513548111798,
  height: 0.2671614100185528}
- {id: 2, label: BODY, length: 0.10114174183770032, volume: 0.2658416897802432, height: 0.6500341763499657}
- {id: 3, label: HEAD_UPARM, length: 0.10421612860658709, volume: 0.144655429912524,
  height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.23945491135973743, volume: 0.19436739918924684,
  height: 0.2662337662337662}
- {id: 5, label: ARM_A, length: 0.10041864769264909, volume: 0.08630253893748666,
  height: 0.7610389610389608}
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
