id: syn-3105
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.2794716100332413, volume: 0.1889284247981388, height: 0.7488328664799253}
- {id: 1, label: LEG_B, length: 0.2274219768872159, volume: 0.2524976050362666, height: 0.25802879291251374}
- {id: 2, label: LOWBODY, length: 0.06986104341276567, volume: 0.07301218010127276,
  height: 0.5640211640211642}
- {id: 3, label: LOWBODY, length: 0.04300054823095577, volume: 0.024976050362665935,
  height: 0.8539682539682538}
- {id: 4, label: HEAD, length: 0.0332591644887885, volume: 0.07485972355275763, height: 0.9444444444444444}
- {id: 5, label: UNLABELED, length: 0.015447754222048167, volume: 0.007321746270699329,
  height: 0.5158730158730159}
- {id: 6, label: LOWBODY, length: 0.059832900107199466, volume: 0.10277815793075135,
  height: 0.6439909297052154}
- {id: 7, label: BODY, length: 0.03562282053348056, volume: 0.03524018064869303, height: 0.8313492063492063}
- {id: 8, label: LEG_A, length: 0.23608218208430476, volume: 0.24038593129875463,
  height: 0.25144300144300136}
edges:
- [0, 6]
- [0, 7]
- [1, 5]
- [1, 8]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
