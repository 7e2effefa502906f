id: syn-0013
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1689268518998239, volume: 0.10945585698604361, height: 0.6220081135902636}
- {id: 1, label: HEAD, length: 0.07334951182671366, volume: 0.10334012858710993, height: 0.77579185520362}
- {id: 2, label: BODY, length: 0.09900032176059533, volume: 0.22173435784851814, height: 0.5886389850057672}
- {id: 3, label: LEG_B, length: 0.2516673879700604, volume: 0.2397679159479379, height: 0.22028985507246374}
- {id: 4, label: ARM_A, length: 0.1527530339593499, volume: 0.08169985886780619, height: 0.8526018099547511}
- {id: 5, label: LEG_A, length: 0.25430289258345684, volume: 0.2440018817625843, height: 0.22586566541510217}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
