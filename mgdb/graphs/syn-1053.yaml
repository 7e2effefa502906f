id: syn-1053
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c6
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LOWARM_B, length: 0.030880890715096535, volume: 0.012277867528271407,
  height: 0.6315789473684211}
- {id: 1, label: ARM_B, length: 0.06729969718517753, volume: 0.06324717285945072,
  height: 0.7443609022556392}
- {id: 2, label: BODY, length: 0.055076053185418916, volume: 0.0345718901453958, height: 0.669365721997301}
- {id: 3, label: LOWBODY, length: 0.055610492528807155, volume: 0.03675282714054927,
  height: 0.5589225589225588}
- {id: 4, label: LOWARM_A, length: 0.05991399614665279, volume: 0.07625201938610662,
  height: 0.5060428849902534}
- {id: 5, label: LEG_B, length: 0.16122816624106934, volume: 0.1812600969305331, height: 0.22623552344914577}
- {id: 6, label: UNLABELED, length: 0.013434890417726655, volume: 0.006300484652665589,
  height: 0.7017543859649122}
- {id: 7, label: LOWBODY, length: 0.04052613974913487, volume: 0.07003231017770598,
  height: 0.5867446393762183}
- {id: 8, label: HEAD, length: 0.0732380914937953, volume: 0.12059773828756058, height: 0.8499025341130605}
- {id: 9, label: UNLABELED, length: 0.01343489041772666, volume: 0.008319870759289177,
  height: 0.7017543859649122}
- {id: 10, label: LOWBODY, length: 0.05561049252880714, volume: 0.035864297253634894,
  height: 0.5589225589225588}
- {id: 11, label: LEG_A, length: 0.16057556215824131, volume: 0.17899838449111471,
  height: 0.22623552344914577}
- {id: 12, label: LOWBODY, length: 0.05507605318541893, volume: 0.03505654281098546,
  height: 0.669365721997301}
- {id: 13, label: LOWARM_A, length: 0.05991399614665279, volume: 0.06752827140549274,
  height: 0.5060428849902534}
- {id: 14, label: ARM_A, length: 0.06729969718517753, volume: 0.06276252019386107,
  height: 0.7443609022556391}
- {id: 15, label: UNLABELED, length: 0.030880890715096542, volume: 0.010177705977382876,
  height: 0.6315789473684211}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 10]
- [3, 11]
- [3, 13]
- [4, 5]
- [4, 7]
- [4, 10]
- [4, 11]
- [4, 13]
- [5, 7]
- [5, 10]
- [5, 11]
- [5, 13]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 9]
- [7, 10]
- [7, 11]
- [7, 13]
- [8, 9]
- [9, 12]
- [9, 14]
- [10, 11]
- [10, 13]
- [10, 15]
- [11, 13]
- [12, 14]
- [12, 15]
- [13, 15]
- [14, 15]
