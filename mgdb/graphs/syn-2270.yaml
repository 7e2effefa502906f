id: syn-2270
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.19217603718146317, volume: 0.10747309383052904,
  height: 0.7413793103448274}
- {id: 1, label: BODY, length: 0.04285943872157798, volume: 0.06563589510383508, height: 0.7371794871794871}
- {id: 2, label: HEAD_UPARM, length: 0.10170391787748981, volume: 0.17182052448082463,
  height: 0.8910256410256411}
- {id: 3, label: LOWBODY, length: 0.03624802588767903, volume: 0.05517659542216159,
  height: 0.6526251526251526}
- {id: 4, label: BODY_LEGS, length: 0.30014278223950114, volume: 0.3204486887979385,
  height: 0.2947042064689123}
- {id: 5, label: LEG_A, length: 0.2273664196327692, volume: 0.20350159163256026, height: 0.4627255460588794}
- {id: 6, label: LOWARM_A, length: 0.09950337845951956, volume: 0.07594361073215097,
  height: 0.7067307692307693}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
