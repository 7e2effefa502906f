id: syn-0405
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19085971809083122, volume: 0.10625487791281078,
  height: 0.8344226579520696}
- {id: 1, label: LEG_B, length: 0.25134754244281476, volume: 0.24495484446426574,
  height: 0.24875229839768834}
- {id: 2, label: BODY, length: 0.07386167936460569, volume: 0.191214182183075, height: 0.6118827160493826}
- {id: 3, label: HEAD, length: 0.07924030483506207, volume: 0.12041476195785482, height: 0.820216049382716}
- {id: 4, label: LEG_A, length: 0.2549332927564523, volume: 0.2351432712676998, height: 0.24848962437614908}
- {id: 5, label: ARM_A, length: 0.149757462510234, volume: 0.10201806221429366, height: 0.6913580246913579}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
