id: syn-2366
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17076487351562433, volume: 0.13391547327977646,
  height: 0.47794871794871785}
- {id: 1, label: LEG_B, length: 0.1444486343319886, volume: 0.08955640936081033, height: 0.16}
- {id: 2, label: LEG_A, length: 0.08114238807490905, volume: 0.15089067411805798,
  height: 0.34871794871794864}
- {id: 3, label: LOWBODY, length: 0.06389563258819832, volume: 0.12413552217953196,
  height: 0.48}
- {id: 4, label: BODY, length: 0.03594653299768579, volume: 0.053091163115612995,
  height: 0.5948148148148148}
- {id: 5, label: LEG_A, length: 0.23524989243494154, volume: 0.26077541040866226,
  height: 0.22631578947368422}
- {id: 6, label: HEAD, length: 0.07518632782436431, volume: 0.11805798113866574, height: 0.7263492063492062}
- {id: 7, label: ARM_A, length: 0.193365718232288, volume: 0.06957736639888229, height: 0.8269534050179211}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
