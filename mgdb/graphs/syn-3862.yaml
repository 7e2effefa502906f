id: syn-3862
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 720
nodes:
- {id: 0, label: LEG_B, length: 0.23687319579348198, volume: 0.24661713982488725,
  height: 0.30315870570107867}
- {id: 1, label: LEG_A, length: 0.24238698287737687, volume: 0.2422393207747413, height: 0.301617873651772}
- {id: 2, label: BODY, length: 0.08332001997383479, volume: 0.19700185725656671, height: 0.7483702737940027}
- {id: 3, label: ARM_B, length: 0.1617752502788599, volume: 0.09936322631997876, height: 0.7426239799121154}
- {id: 4, label: ARM_A, length: 0.19070796300691448, volume: 0.09657734146988592,
  height: 0.6998359759431383}
- {id: 5, label: HEAD, length: 0.08493658806953204, volume: 0.11820111435394004, height: 0.9152542372881357}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
