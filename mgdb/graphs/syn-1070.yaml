id: syn-1070
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17279130879605611, volume: 0.10888830393963322,
  height: 0.8688683827100536}
- {id: 1, label: LEG_B, length: 0.23739321971509947, volume: 0.23751864525752392,
  height: 0.2622401073105297}
- {id: 2, label: LOWBODY, length: 0.07699397407461286, volume: 0.1963674651224006,
  height: 0.6549295774647887}
- {id: 3, label: BODY, length: 0.01880666706111869, volume: 0.014740721242432217,
  height: 0.7746478873239436}
- {id: 4, label: HEAD, length: 0.08263035603054185, volume: 0.1273142054926735, height: 0.8943661971830986}
- {id: 5, label: LEG_A, length: 0.23295347715629763, volume: 0.21760112310257085,
  height: 0.2746478873239437}
- {id: 6, label: ARM_A, length: 0.1784309971662734, volume: 0.09756953584276563, height: 0.8467274233637118}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
