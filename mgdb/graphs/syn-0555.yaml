id: syn-0555
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18192638147925186, volume: 0.0980268681780017, height: 0.7774122807017544}
- {id: 1, label: LEG_B, length: 0.21552233596036482, volume: 0.25283375314861467,
  height: 0.25308641975308643}
- {id: 2, label: LOWBODY, length: 0.066909544290809, volume: 0.0725230898404702, height: 0.5794346978557506}
- {id: 3, label: BODY, length: 0.057888636440843244, volume: 0.09529806884970615,
  height: 0.6129718234981393}
- {id: 4, label: HEAD, length: 0.08419184258462788, volume: 0.1289882451721243, height: 0.8673245614035089}
- {id: 5, label: LEG_A, length: 0.2153441989413599, volume: 0.25881612090680106, height: 0.2585743638375218}
- {id: 6, label: ARM_A, length: 0.17821706030274345, volume: 0.09351385390428213,
  height: 0.7774122807017544}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
