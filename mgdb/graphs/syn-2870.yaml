id: syn-2870
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19725373673716434, volume: 0.15396995708154507,
  height: 0.5615155385270328}
- {id: 1, label: HEAD, length: 0.07251972058053019, volume: 0.10901287553648069, height: 0.7583652618135376}
- {id: 2, label: LEG_B, length: 0.22908071408373856, volume: 0.18218884120171674,
  height: 0.20498084291187735}
- {id: 3, label: LOWBODY, length: 0.06638265295357731, volume: 0.15912017167381973,
  height: 0.5459770114942529}
- {id: 4, label: BODY, length: 0.020004138693965497, volume: 0.028111587982832614,
  height: 0.650383141762452}
- {id: 5, label: LOWARM_A, length: 0.026100721584372454, volume: 0.028433476394849784,
  height: 0.4375478927203064}
- {id: 6, label: ARM_A, length: 0.1540847703232311, volume: 0.07993562231759656, height: 0.8389483419209933}
- {id: 7, label: LEG_A, length: 0.23457354504342057, volume: 0.2592274678111588, height: 0.24121627129697573}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
