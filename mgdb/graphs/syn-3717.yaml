id: syn-3717
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.01399562588947029, volume: 0.00042905301869445293,
  height: 0.873529411764706}
- {id: 1, label: ARM_B, length: 0.18032142279368696, volume: 0.10278884462151394,
  height: 0.8506535947712418}
- {id: 2, label: UNLABELED, length: 0.012803699142792977, volume: 0.0003677597303095311,
  height: 0.8823529411764706}
- {id: 3, label: LEG_B, length: 0.23875000103961488, volume: 0.27263254673613235,
  height: 0.26613876319758667}
- {id: 4, label: BODY, length: 0.06628092929392537, volume: 0.14998467667790377, height: 0.6590849673202615}
- {id: 5, label: HEAD_UPARM, length: 0.1658721983017894, volume: 0.1447747471651854,
  height: 0.9199346405228757}
- {id: 6, label: ARM_A, length: 0.09764725365373793, volume: 0.0937174379405455, height: 0.835294117647059}
- {id: 7, label: LEG_A, length: 0.19542768722417947, volume: 0.2322402696904689, height: 0.44659197012138185}
- {id: 8, label: UNLABELED, length: 0.028901182660802757, volume: 0.0030646644192460926,
  height: 0.9235294117647059}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
