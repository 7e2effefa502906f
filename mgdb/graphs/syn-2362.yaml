id: syn-2362
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10019195617723936, volume: 0.08135414310487823,
  height: 0.6101651186790505}
- {id: 1, label: BODY, length: 0.06838030282069286, volume: 0.04237352031968635, height: 0.713235294117647}
- {id: 2, label: ARM_B, length: 0.07172205174857675, volume: 0.0627309055266531, height: 0.7843137254901962}
- {id: 3, label: UNLABELED, length: 0.013942290390013979, volume: 0.006333408731056323,
  height: 0.7352941176470589}
- {id: 4, label: LEG_B, length: 0.1958158165465609, volume: 0.21857799894443192, height: 0.2787493375728669}
- {id: 5, label: LOWBODY, length: 0.05706390185712405, volume: 0.10774334615094625,
  height: 0.6241830065359477}
- {id: 6, label: HEAD, length: 0.08771121189909395, volume: 0.13941038980622789, height: 0.8668730650154799}
- {id: 7, label: ARM_A, length: 0.14799328566601286, volume: 0.1043504486164518, height: 0.8176977687626773}
- {id: 8, label: LEG_A, length: 0.20474353521408564, volume: 0.23486390711000532,
  height: 0.26052128168340505}
- {id: 9, label: UNLABELED, length: 0.01914449578226905, volume: 0.0011309658448314863,
  height: 0.832720588235294}
- {id: 10, label: UNLABELED, length: 0.03329115189833067, volume: 0.0011309658448314863,
  height: 0.801470588235294}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 8]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 9]
- [7, 10]
- [9, 10]
