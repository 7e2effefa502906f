id: syn-3484
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.14941020226698626, volume: 0.09529837251356238,
  height: 0.7172218284904323}
- {id: 1, label: BODY, length: 0.06906128977641518, volume: 0.03484026522001205, height: 0.7771084337349398}
- {id: 2, label: BODY_LEGS, length: 0.47832173875635947, volume: 0.5839059674502711,
  height: 0.35137565186117614}
- {id: 3, label: HEAD_UPARM, length: 0.15379656693325275, volume: 0.19246534056660639,
  height: 0.8849397590361445}
- {id: 4, label: ARM_A, length: 0.14941020226698626, volume: 0.09349005424954791,
  height: 0.7165131112686037}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
