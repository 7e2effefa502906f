id: syn-2096
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.0270628561170255, volume: 0.003959491357648672,
  height: 0.9068627450980393}
- {id: 1, label: ARM_B, length: 0.1473108372251476, volume: 0.09518008071270846, height: 0.8519607843137255}
- {id: 2, label: UNLABELED, length: 0.016924109936257432, volume: 0.0006091525165613341,
  height: 0.9007352941176471}
- {id: 3, label: LEG_B, length: 0.1843643113557815, volume: 0.23513287139267497, height: 0.27246732026143794}
- {id: 4, label: BODY, length: 0.06335139269726801, volume: 0.03578771034797838, height: 0.7323529411764707}
- {id: 5, label: LOWBODY, length: 0.0709586065193506, volume: 0.16736465392522654,
  height: 0.6112132352941175}
- {id: 6, label: HEAD, length: 0.07843489117411984, volume: 0.12822660473616085, height: 0.8741830065359478}
- {id: 7, label: LEG_A, length: 0.19576386793827913, volume: 0.2345998629406838, height: 0.2657563025210084}
- {id: 8, label: ARM_A, length: 0.1500275060765485, volume: 0.09563694510012945, height: 0.851470588235294}
- {id: 9, label: UNLABELED, length: 0.016924109936257432, volume: 0.0009137287748420012,
  height: 0.9007352941176471}
- {id: 10, label: UNLABELED, length: 0.01538694739085454, volume: 0.0006091525165613341,
  height: 0.9080882352941178}
- {id: 11, label: UNLABELED, length: 0.011675908726170978, volume: 0.0006852965811315009,
  height: 0.9019607843137255}
- {id: 12, label: UNLABELED, length: 0.021814654906939027, volume: 0.001294449097692835,
  height: 0.8882352941176471}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 11]
- [9, 11]
- [10, 11]
- [10, 12]
- [11, 12]
