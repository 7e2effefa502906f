id: syn-1662
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16970923236452531, volume: 0.10022507612869058,
  height: 0.7615830115830117}
- {id: 1, label: LEG_B, length: 0.23025487163163852, volume: 0.2269296968092149, height: 0.27624135763670643}
- {id: 2, label: BODY, length: 0.09219863188565254, volume: 0.21276314047398387, height: 0.6824324324324325}
- {id: 3, label: HEAD, length: 0.06882756840211356, volume: 0.10883092810803655, height: 0.9111969111969112}
- {id: 4, label: LEG_A, length: 0.24070677471534985, volume: 0.2029657089898054, height: 0.24804804804804795}
- {id: 5, label: ARM_A, length: 0.19830292100072008, volume: 0.14828544949026876,
  height: 0.7325119236883942}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
