id: syn-3287
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18582552617688833, volume: 0.11072136647857252,
  height: 0.78380187416332}
- {id: 1, label: LEG_B, length: 0.21778209234732065, volume: 0.23921000457526306,
  height: 0.46865723764623707}
- {id: 2, label: BODY, length: 0.07347335977654075, volume: 0.14663718163794418, height: 0.6869832270257502}
- {id: 3, label: HEAD, length: 0.07543670337144825, volume: 0.11644044532560623, height: 0.9029057406094968}
- {id: 4, label: ARM_A, length: 0.20537578538178736, volume: 0.16501448833307916,
  height: 0.732508983301628}
- {id: 5, label: LEG_A, length: 0.24210653294601475, volume: 0.22197651364953483,
  height: 0.26786390846404484}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
