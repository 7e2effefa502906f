id: syn-1044
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.13236501989668217, volume: 0.1014983492762211, height: 0.7971014492753622}
- {id: 1, label: LEG_B, length: 0.21546085112327712, volume: 0.22559891644798102,
  height: 0.41603247082699146}
- {id: 2, label: LOWBODY, length: 0.04982071546263437, volume: 0.05206128841107255,
  height: 0.7000000000000001}
- {id: 3, label: LOWARM_A, length: 0.08627101496845611, volume: 0.03733175315330568,
  height: 0.8504566210045662}
- {id: 4, label: LOWBODY, length: 0.046074395080444516, volume: 0.09244053161770929,
  height: 0.6428209030948757}
- {id: 5, label: BODY, length: 0.04447858230691213, volume: 0.037670363159231356,
  height: 0.7554540842212075}
- {id: 6, label: HEAD, length: 0.05724501509239103, volume: 0.11817489206806062, height: 0.9227549467275495}
- {id: 7, label: LEG_A, length: 0.23591938617252023, volume: 0.2403284517057479, height: 0.2755961440892946}
- {id: 8, label: ARM_A, length: 0.13236501989668217, volume: 0.09489545416067045,
  height: 0.7976970418900137}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [0, 8]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
