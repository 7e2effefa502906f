id: syn-0200
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24536690755742194, volume: 0.10583968618162977,
  height: 0.7416851441241685}
- {id: 1, label: BODY_LEGS, length: 0.4005993843156121, volume: 0.6800384871586115,
  height: 0.37877684746996726}
- {id: 2, label: HEAD, length: 0.10866680056954402, volume: 0.11124269114055213, height: 0.9017216642754663}
- {id: 3, label: ARM_A, length: 0.24536690755742196, volume: 0.10287913551920655,
  height: 0.7416851441241685}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
