//! The vehicle instance at the boundary: `fmi2_export::boundary`'s tag and component
//! implementations bound to [`Instance`].

use super::instance::{Instance, INSTANCE_MAGIC};

fmi2_export::component!(Instance, INSTANCE_MAGIC);
