//! The 34 functions of FMI 2.0 Co-Simulation with their typedefs, written once for the
//! tests that load, call or type-check them.

/// Calls the macro `$m` with `fmi2Instantiate: fmi2InstantiateTYPE;` (its typedef names
/// the callback struct, so some checks treat it apart) followed by the other 33 as
/// `name: typedef` pairs.
macro_rules! fmi2_functions {
    ($m:ident) => {
        $m! {
            fmi2Instantiate: fmi2InstantiateTYPE;
            fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
            fmi2GetVersion: fmi2GetVersionTYPE,
            fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
            fmi2FreeInstance: fmi2FreeInstanceTYPE,
            fmi2SetupExperiment: fmi2SetupExperimentTYPE,
            fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
            fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
            fmi2Terminate: fmi2TerminateTYPE,
            fmi2Reset: fmi2ResetTYPE,
            fmi2GetReal: fmi2GetRealTYPE,
            fmi2GetInteger: fmi2GetIntegerTYPE,
            fmi2GetBoolean: fmi2GetBooleanTYPE,
            fmi2GetString: fmi2GetStringTYPE,
            fmi2SetReal: fmi2SetRealTYPE,
            fmi2SetInteger: fmi2SetIntegerTYPE,
            fmi2SetBoolean: fmi2SetBooleanTYPE,
            fmi2SetString: fmi2SetStringTYPE,
            fmi2GetFMUstate: fmi2GetFMUstateTYPE,
            fmi2SetFMUstate: fmi2SetFMUstateTYPE,
            fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
            fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
            fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
            fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
            fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
            fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
            fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
            fmi2DoStep: fmi2DoStepTYPE,
            fmi2CancelStep: fmi2CancelStepTYPE,
            fmi2GetStatus: fmi2GetStatusTYPE,
            fmi2GetRealStatus: fmi2GetRealStatusTYPE,
            fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
            fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
            fmi2GetStringStatus: fmi2GetStringStatusTYPE,
        }
    };
}
