id: syn-0750
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.20368947304027188, volume: 0.1717497773820125, height: 0.6861213235294117}
- {id: 1, label: LEG_B, length: 0.2195393773492806, volume: 0.21282279608192345, height: 0.25084459459459457}
- {id: 2, label: BODY, length: 0.06978175218230034, volume: 0.1680765805877115, height: 0.6328124999999999}
- {id: 3, label: HEAD, length: 0.08707576548984698, volume: 0.12154942119323242, height: 0.8818359374999999}
- {id: 4, label: ARM_A, length: 0.19196034217345292, volume: 0.09182991985752449,
  height: 0.862591911764706}
- {id: 5, label: LEG_A, length: 0.22795328976484724, volume: 0.23397150489759572,
  height: 0.2572408536585365}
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
