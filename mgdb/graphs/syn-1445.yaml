id: syn-1445
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1903089825688362, volume: 0.09049100500473421, height: 0.8862612612612611}
- {id: 1, label: LEG_B, length: 0.2202580896838865, volume: 0.22967672122277832, height: 0.27634611355541583}
- {id: 2, label: BODY, length: 0.08957768608077507, volume: 0.2400919788989585, height: 0.6826826826826827}
- {id: 3, label: HEAD, length: 0.06681222320904603, volume: 0.10685783849587449, height: 0.9111969111969112}
- {id: 4, label: LEG_A, length: 0.23929001719497073, volume: 0.2446909238468822, height: 0.2608778991757714}
- {id: 5, label: ARM_A, length: 0.1937530012624855, volume: 0.08819153253077236, height: 0.8870120120120119}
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
