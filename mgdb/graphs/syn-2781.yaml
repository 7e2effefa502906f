id: syn-2781
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19980275246637913, volume: 0.1528044359138409, height: 0.5939604377104378}
- {id: 1, label: LEG_B, length: 0.2298344135056072, volume: 0.20068244828321605, height: 0.2078928823114869}
- {id: 2, label: UNLABELED, length: 0.013972451260758618, volume: 0.009916826615483045,
  height: 0.4419191919191919}
- {id: 3, label: BODY, length: 0.07145032684944097, volume: 0.1761569631051397, height: 0.5461229946524064}
- {id: 4, label: HEAD, length: 0.07602122037645037, volume: 0.11164427383237364, height: 0.7493315508021389}
- {id: 5, label: LEG_A, length: 0.22527226088863098, volume: 0.2531456600554489, height: 0.23839458413926506}
- {id: 6, label: ARM_A, length: 0.18364657465273265, volume: 0.09564939219449776,
  height: 0.824810606060606}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
