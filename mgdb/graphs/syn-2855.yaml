id: syn-2855
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15862312909195045, volume: 0.0909859452604882, height: 0.7119428090832631}
- {id: 1, label: BODY, length: 0.01110874770979317, volume: 0.014583113177639224,
  height: 0.7926829268292683}
- {id: 2, label: LEG_B, length: 0.2276757123828881, volume: 0.25509880587551514, height: 0.41103104212860303}
- {id: 3, label: HEAD, length: 0.07547675278433935, volume: 0.10926767409912289, height: 0.9024390243902439}
- {id: 4, label: LOWBODY, length: 0.06772108199924408, volume: 0.17774490119412448,
  height: 0.6829268292682926}
- {id: 5, label: ARM_A, length: 0.20450523707078258, volume: 0.09637535665222444,
  height: 0.8825104104699584}
- {id: 6, label: LEG_A, length: 0.25488933896100224, volume: 0.25594420374088556,
  height: 0.27059364933271973}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
