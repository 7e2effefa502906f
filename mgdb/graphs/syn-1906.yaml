id: syn-1906
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19218071302921375, volume: 0.16168003775365739,
  height: 0.6972624798711755}
- {id: 1, label: LEG_B, length: 0.21902038944440166, volume: 0.18924020764511562,
  height: 0.23696271522358484}
- {id: 2, label: LOWBODY, length: 0.02038123956701231, volume: 0.029919773478055686,
  height: 0.5024154589371981}
- {id: 3, label: BODY, length: 0.0833470448557656, volume: 0.1750825861255309, height: 0.6313405797101449}
- {id: 4, label: HEAD, length: 0.07967750908433445, volume: 0.11524303916941954, height: 0.8832054560954818}
- {id: 5, label: ARM_A, length: 0.1776752367317508, volume: 0.10448324681453515, height: 0.7048309178743961}
- {id: 6, label: LEG_A, length: 0.22771786728752147, volume: 0.22435110901368568,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
