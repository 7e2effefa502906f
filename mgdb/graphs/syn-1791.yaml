id: syn-1791
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17833899635457365, volume: 0.10396651764482069,
  height: 0.7048309178743961}
- {id: 1, label: BODY, length: 0.08397627938546161, volume: 0.19299914391705505, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.08100238169127157, volume: 0.11823456672690952, height: 0.8832054560954818}
- {id: 3, label: LEG_B, length: 0.24413903912016066, volume: 0.2545419956244649, height: 0.2615436467812605}
- {id: 4, label: ARM_A, length: 0.18103895779407245, volume: 0.10463235993531818,
  height: 0.7048309178743961}
- {id: 5, label: LEG_A, length: 0.23150434565446001, volume: 0.22562541615143153,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
