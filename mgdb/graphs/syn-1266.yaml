id: syn-1266
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17416170547675783, volume: 0.08085749866571784,
  height: 0.8370786516853931}
- {id: 1, label: BODY, length: 0.02043195193079407, volume: 0.027486212417719265,
  height: 0.6573033707865168}
- {id: 2, label: HEAD, length: 0.08227298269841038, volume: 0.11892901618929017, height: 0.7528089887640449}
- {id: 3, label: LOWBODY, length: 0.07157015856078129, volume: 0.15362035225048923,
  height: 0.5617977528089888}
- {id: 4, label: LEG_B, length: 0.25317343600209213, volume: 0.2728162248710194, height: 0.23667224480038243}
- {id: 5, label: ARM_A, length: 0.18968164850342017, volume: 0.16776374310620887,
  height: 0.6095505617977528}
- {id: 6, label: UNLABELED, length: 0.010816211850857028, volume: 0.002134851449919943,
  height: 0.4831460674157303}
- {id: 7, label: LEG_A, length: 0.19789190497688697, volume: 0.1763921010496353, height: 0.36922596754057435}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
