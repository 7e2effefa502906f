id: syn-0672
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.2137026081480904, volume: 0.16978609625668448, height: 0.5773993808049535}
- {id: 1, label: LEG_B, length: 0.22335773177236704, volume: 0.21111853832442068,
  height: 0.2112375533428165}
- {id: 2, label: BODY, length: 0.07099543633005162, volume: 0.16020499108734404, height: 0.5328947368421052}
- {id: 3, label: HEAD, length: 0.08859023700888034, volume: 0.12009803921568628, height: 0.7425986842105262}
- {id: 4, label: ARM_A, length: 0.17143600297535214, volume: 0.10461229946524064,
  height: 0.8157894736842105}
- {id: 5, label: LEG_A, length: 0.23191798376525852, volume: 0.23418003565062387,
  height: 0.21662387676508338}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
