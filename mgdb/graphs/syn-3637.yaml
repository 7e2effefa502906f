id: syn-3637
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_r+kick_r+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_r
  left_arm_pose: kick_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1494584272125194, volume: 0.10928961748633881, height: 0.7462277091906719}
- {id: 1, label: LEG_B, length: 0.2397223355605275, volume: 0.24470065453672013, height: 0.2505446623093681}
- {id: 2, label: BODY, length: 0.06763708576372851, volume: 0.16537560799855883, height: 0.6489197530864198}
- {id: 3, label: HEAD, length: 0.09740591340378091, volume: 0.1268239956764547, height: 0.8820987654320988}
- {id: 4, label: LEG_A, length: 0.21728574719506816, volume: 0.2418182909986189, height: 0.27858293075684387}
- {id: 5, label: ARM_A, length: 0.18850321256085703, volume: 0.1098901098901099, height: 0.7921254587921254}
- {id: 6, label: UNLABELED, length: 0.01868707853514088, volume: 0.0007205908845253109,
  height: 0.7191358024691358}
- {id: 7, label: UNLABELED, length: 0.021300199768377572, volume: 0.0013811325286735125,
  height: 0.7111111111111111}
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
- [5, 6]
- [5, 7]
- [6, 7]
