id: syn-2784
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_r+arms_forward+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_r
  left_arm_pose: arms_forward
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15416476470347798, volume: 0.09076122316200391,
  height: 0.771604938271605}
- {id: 1, label: HEAD, length: 0.08250462798674539, volume: 0.11960529169377576, height: 0.9005083514887436}
- {id: 2, label: LEG_B, length: 0.26079322163472496, volume: 0.2664281067013663, height: 0.2816555872111427}
- {id: 3, label: BODY, length: 0.07262616005991715, volume: 0.17393190197354153, height: 0.6916323731138547}
- {id: 4, label: ARM_A, length: 0.17538676865189357, volume: 0.09748427672955975,
  height: 0.8571428571428571}
- {id: 5, label: LEG_A, length: 0.254524456963241, volume: 0.2517891997397528, height: 0.29638028050726467}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
