id: syn-2710
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.27292336002808637, volume: 0.2546689303904923, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.16874593318158979, volume: 0.10112478777589134,
  height: 0.7702821869488538}
- {id: 2, label: BODY, length: 0.0803582746869517, volume: 0.15227079796264856, height: 0.6916323731138547}
- {id: 3, label: HEAD_UPARM, length: 0.08609898058043165, volume: 0.14325127334465196,
  height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.2793333239263338, volume: 0.25318336162988114, height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.11254012759660664, volume: 0.09550084889643463,
  height: 0.7336860670194002}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
