id: syn-0606
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.2989017057028171, volume: 0.19925650557620816, height: 0.7910756501182035}
- {id: 1, label: LEG_B, length: 0.24425360727323023, volume: 0.21115241635687731,
  height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.04226935721016345, volume: 0.03218268720127456, height: 0.8626543209876543}
- {id: 3, label: LOWBODY, length: 0.08867125549011287, volume: 0.21614445034519383,
  height: 0.667483660130719}
- {id: 4, label: LOWBODY, length: 0.02476081618092078, volume: 0.0177376526818906,
  height: 0.8305555555555556}
- {id: 5, label: HEAD, length: 0.04952163236184151, volume: 0.09814126394052045, height: 0.9305555555555555}
- {id: 6, label: LEG_A, length: 0.251621625780914, volume: 0.22538502389803503, height: 0.26697530864197516}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
