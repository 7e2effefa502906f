id: syn-4452
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.11445598248656608, volume: 0.09367336929867584,
  height: 0.5859649122807017}
- {id: 1, label: LEG_A, length: 0.05709754718309675, volume: 0.021824423737126043,
  height: 0.46588693957115}
- {id: 2, label: LOWARM_B, length: 0.03768246134864511, volume: 0.012996566944580679,
  height: 0.3709273182957393}
- {id: 3, label: LEG_B, length: 0.12824108828739553, volume: 0.086194212849436, height: 0.16746411483253587}
- {id: 4, label: LEG_A, length: 0.02802139966056088, volume: 0.01667484060814125,
  height: 0.381578947368421}
- {id: 5, label: LEG_B, length: 0.033466505781915165, volume: 0.028690534575772444,
  height: 0.4210526315789474}
- {id: 6, label: LEG_A, length: 0.055843255132639005, volume: 0.11218734673859737,
  height: 0.49317738791423005}
- {id: 7, label: BODY, length: 0.025441132490424692, volume: 0.021947032859244733,
  height: 0.7473684210526317}
- {id: 8, label: LOWBODY, length: 0.05425175353005668, volume: 0.122854340362923,
  height: 0.6403508771929824}
- {id: 9, label: HEAD, length: 0.07831729808052987, volume: 0.12469347719470329, height: 0.8859649122807018}
- {id: 10, label: LEG_A, length: 0.046554301657658254, volume: 0.08521333987248653,
  height: 0.5043859649122807}
- {id: 11, label: ARM_A, length: 0.0921501285413327, volume: 0.0923246689553703, height: 0.6795321637426902}
- {id: 12, label: LEG_B, length: 0.026600806767745285, volume: 0.03445316331535067,
  height: 0.4239766081871345}
- {id: 13, label: LEG_A, length: 0.12898364939874843, volume: 0.10605689063266308,
  height: 0.21128909229595724}
- {id: 14, label: LEG_B, length: 0.04085075039451568, volume: 0.01974006866110839,
  height: 0.5087719298245614}
- {id: 15, label: LOWARM_A, length: 0.05204193925816995, volume: 0.020475723393820502,
  height: 0.48245614035087725}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [0, 7]
- [0, 8]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [5, 6]
- [6, 8]
- [6, 10]
- [7, 8]
- [7, 9]
- [7, 11]
- [8, 10]
- [9, 11]
- [10, 12]
- [10, 14]
- [11, 14]
- [11, 15]
- [12, 13]
- [12, 14]
- [12, 15]
- [13, 15]
- [14, 15]
