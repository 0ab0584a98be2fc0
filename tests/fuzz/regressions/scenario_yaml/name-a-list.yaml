name: [crate]
