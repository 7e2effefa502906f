id: syn-0226
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1518933299971929, volume: 0.09751523675574308, height: 0.7551351351351351}
- {id: 1, label: LEG_B, length: 0.25269248783202597, volume: 0.24941397093295825,
  height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.0803679925274118, volume: 0.20987654320987653, height: 0.6764705882352942}
- {id: 3, label: HEAD, length: 0.07594828654626314, volume: 0.10579778090326614, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.2531212610191472, volume: 0.23738084075636817, height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.18597664207795894, volume: 0.10001562744178778,
  height: 0.8346581875993642}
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
