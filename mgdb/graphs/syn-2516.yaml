id: syn-2516
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1716262830471955, volume: 0.10551594746716696, height: 0.738157894736842}
- {id: 1, label: LEG_B, length: 0.2419900704692822, volume: 0.24292682926829268, height: 0.2825956937799043}
- {id: 2, label: BODY, length: 0.07823516999631133, volume: 0.16637898686679173, height: 0.6644736842105263}
- {id: 3, label: HEAD, length: 0.08358372205486131, volume: 0.1272045028142589, height: 0.8939628482972135}
- {id: 4, label: ARM_A, length: 0.19348243084060301, volume: 0.164577861163227, height: 0.7266917293233083}
- {id: 5, label: LEG_A, length: 0.2310823235917466, volume: 0.19339587242026263, height: 0.25467836257309934}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
