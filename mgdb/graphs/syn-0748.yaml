id: syn-0748
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16988071839091726, volume: 0.1051792828685259, height: 0.791213982050071}
- {id: 1, label: LEG_B, length: 0.27430530185205054, volume: 0.2661354581673307, height: 0.26997716894977175}
- {id: 2, label: HEAD, length: 0.08066407710509947, volume: 0.11519635742743312, height: 0.9031963470319636}
- {id: 3, label: BODY, length: 0.07733075104160508, volume: 0.16767216846898123, height: 0.6858447488584474}
- {id: 4, label: LEG_A, length: 0.2281524636766815, volume: 0.2446215139442231, height: 0.45606414968259273}
- {id: 5, label: ARM_A, length: 0.1696666879336462, volume: 0.10119521912350597, height: 0.8708414872798436}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
