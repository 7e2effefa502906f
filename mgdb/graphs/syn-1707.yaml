id: syn-1707
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22144002486171072, volume: 0.20284360189573464,
  height: 0.26623376623376616}
- {id: 1, label: LOWBODY, length: 0.08957189997672634, volume: 0.24777251184834126,
  height: 0.6493506493506492}
- {id: 2, label: ARM_B, length: 0.1949592326344721, volume: 0.10293838862559243, height: 0.6692131398013752}
- {id: 3, label: LEG_A, length: 0.22775863529375406, volume: 0.2159241706161138, height: 0.255017709563164}
- {id: 4, label: BODY, length: 0.012235028949078604, volume: 0.01127962085308057,
  height: 0.7792207792207791}
- {id: 5, label: HEAD, length: 0.0933712595321629, volume: 0.12047393364928911, height: 0.9018759018759018}
- {id: 6, label: ARM_A, length: 0.16066391875209524, volume: 0.09876777251184836,
  height: 0.8222122704881324}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
