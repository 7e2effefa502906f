id: syn-2816
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17803166272674004, volume: 0.09887737478411053,
  height: 0.882716049382716}
- {id: 1, label: LEG_B, length: 0.25695844926577116, volume: 0.26802677029360966,
  height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.07990814494292972, volume: 0.1788644214162349, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.07568490625738318, volume: 0.11474525043177893, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.24844170084354014, volume: 0.24535837651122624,
  height: 0.29638028050726467}
- {id: 5, label: ARM_A, length: 0.16097513596363577, volume: 0.09412780656303972,
  height: 0.7186036611323968}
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
