id: syn-4168
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1080
nodes:
- {id: 0, label: LEG_A, length: 0.2652017597653798, volume: 0.2611701446677762, height: 0.32672349888806523}
- {id: 1, label: LOWARM_A, length: 0.05808250250014396, volume: 0.05018563564204328,
  height: 0.5758998435054773}
- {id: 2, label: LEG_B, length: 0.07827972128417908, volume: 0.035718858020739985,
  height: 0.061971830985915514}
- {id: 3, label: LEG_A, length: 0.17070245670535597, volume: 0.17539367558571248,
  height: 0.34532193158953717}
- {id: 4, label: LOWBODY, length: 0.023543548880870117, volume: 0.01613109717065677,
  height: 0.568661971830986}
- {id: 5, label: BODY_ARM, length: 0.07971318046762188, volume: 0.12354372039431573,
  height: 0.676056338028169}
- {id: 6, label: HEAD_UPARM, length: 0.10062712884337847, volume: 0.1808987325566509,
  height: 0.8802816901408451}
- {id: 7, label: BODY, length: 0.06598081739138029, volume: 0.05031366022276278, height: 0.5923317683881063}
- {id: 8, label: ARM_A, length: 0.0694404466329835, volume: 0.09281782102163617, height: 0.7131882202304738}
- {id: 9, label: LOWARM_B, length: 0.08842843752870702, volume: 0.013826654717705802,
  height: 0.5492957746478874}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
