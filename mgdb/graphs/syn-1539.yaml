id: syn-1539
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l+arms_raised+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
  left_arm_pose: arms_raised
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03801900688142815, volume: 0.004807692307692308,
  height: 0.6321839080459769}
- {id: 1, label: ARM_B, length: 0.16976372409252574, volume: 0.09575320512820512,
  height: 0.694683908045977}
- {id: 2, label: LEG_B, length: 0.22084170551733276, volume: 0.2267628205128205, height: 0.23505301612759505}
- {id: 3, label: BODY, length: 0.08636189497300953, volume: 0.22609508547008547, height: 0.5806726266496381}
- {id: 4, label: HEAD, length: 0.06698925494208478, volume: 0.11084401709401709, height: 0.7750410509031198}
- {id: 5, label: LEG_A, length: 0.23992406175161354, volume: 0.24131944444444442,
  height: 0.22189614412651823}
- {id: 6, label: ARM_A, length: 0.17810035184200554, volume: 0.09441773504273504,
  height: 0.8455037187288706}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
