id: syn-1952
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.2007240418063167, volume: 0.16599456063021667, height: 0.6976284584980237}
- {id: 1, label: LEG_B, length: 0.23228703813910231, volume: 0.1983494326174623, height: 0.24311594202898554}
- {id: 2, label: LOWBODY, length: 0.0199816667042572, volume: 0.016599456063021666,
  height: 0.5144927536231885}
- {id: 3, label: BODY, length: 0.073152287747327, volume: 0.17659195348401016, height: 0.6391304347826088}
- {id: 4, label: LEG_A, length: 0.24180175261888487, volume: 0.23314264278345684,
  height: 0.2794068082237951}
- {id: 5, label: HEAD, length: 0.08241433773582034, volume: 0.1149770233517772, height: 0.8899456521739131}
- {id: 6, label: ARM_A, length: 0.1496388752482914, volume: 0.09434493107005534, height: 0.6780936454849499}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
