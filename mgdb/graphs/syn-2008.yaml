id: syn-2008
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.15376944316353117, volume: 0.10029810558707566,
  height: 0.8428888888888886}
- {id: 1, label: LEG_B, length: 0.24053916834304356, volume: 0.2531012597365131, height: 0.27499999999999997}
- {id: 2, label: BODY, length: 0.07180448739408007, volume: 0.18732570439465332, height: 0.6879166666666666}
- {id: 3, label: HEAD, length: 0.11416522327637134, volume: 0.11953072410808731, height: 0.9354545454545454}
- {id: 4, label: LEG_A, length: 0.24014523447106492, volume: 0.24406192903163765,
  height: 0.27499999999999997}
- {id: 5, label: ARM_A, length: 0.17957644335190906, volume: 0.0956822771420329, height: 0.895151515151515}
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
