id: syn-2371
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l+arm_raised_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10398021916260232, volume: 0.07789489422142484,
  height: 0.5059905862216517}
- {id: 1, label: LOWBODY, length: 0.07096576556627794, volume: 0.041788143828960164,
  height: 0.5914634146341462}
- {id: 2, label: ARM_B, length: 0.07443386619197159, volume: 0.06840098676833371,
  height: 0.6504065040650406}
- {id: 3, label: UNLABELED, length: 0.011211678297820464, volume: 0.005905658966883456,
  height: 0.6097560975609756}
- {id: 4, label: LEG_B, length: 0.2032196225812462, volume: 0.21671525753158408, height: 0.23115798725554815}
- {id: 5, label: BODY, length: 0.030548962941678668, volume: 0.05404799282350303,
  height: 0.6280487804878049}
- {id: 6, label: LOWBODY, length: 0.060863403176201716, volume: 0.11265605143156164,
  height: 0.5228267667292057}
- {id: 7, label: HEAD, length: 0.06863027444989454, volume: 0.11938401734320103, height: 0.7439024390243905}
- {id: 8, label: LEG_A, length: 0.21248489874801843, volume: 0.2326381101891306, height: 0.21604203846916517}
- {id: 9, label: ARM_A, length: 0.16366130888428818, volume: 0.07056888689541752,
  height: 0.8357469512195123}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [0, 8]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [7, 9]
