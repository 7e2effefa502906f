id: syn-3883
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1260
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13203865878368634, volume: 0.3488550594857362,
  height: 0.7580624842529604}
- {id: 1, label: LEG_A, length: 0.22515269558890516, volume: 0.15837277728028656,
  height: 0.280026455026455}
- {id: 2, label: LEG_B, length: 0.1932598716630798, volume: 0.15645388256364334, height: 0.3668430335097002}
- {id: 3, label: ARM_A, length: 0.19439334098977265, volume: 0.11948317768965076,
  height: 0.8741679467485918}
- {id: 4, label: ARM_B, length: 0.16979331468374614, volume: 0.09453754637328898,
  height: 0.8167254556143446}
- {id: 5, label: HEAD, length: 0.08536211829080986, volume: 0.12229755660739414, height: 0.9742063492063492}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
