id: syn-0167
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24960831874854453, volume: 0.08777524677296886,
  height: 0.866749688667497}
- {id: 1, label: BODY_LEGS, length: 0.42147152653071485, volume: 0.7234624145785876,
  height: 0.36544410075121514}
- {id: 2, label: HEAD, length: 0.09836565647876692, volume: 0.10372057706909643, height: 0.9031963470319636}
- {id: 3, label: ARM_A, length: 0.23055449824197363, volume: 0.085041761579347, height: 0.8647812638091033}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
