id: syn-0746
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23404135722964087, volume: 0.22397161547843444,
  height: 0.3996702181633689}
- {id: 1, label: ARM_B, length: 0.14346462811656177, volume: 0.10699634105776694,
  height: 0.7198007471980075}
- {id: 2, label: HEAD, length: 0.08434156799222324, volume: 0.12063421665373102, height: 0.9031963470319636}
- {id: 3, label: BODY, length: 0.08938276362239955, volume: 0.18361237387737, height: 0.6852359208523591}
- {id: 4, label: LEG_A, length: 0.27136785796497087, volume: 0.26654839782681006,
  height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.17740182507420377, volume: 0.09823705510588758,
  height: 0.8708414872798436}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
