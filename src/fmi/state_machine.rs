//! The call-order state machine of FMI 2.0 co-simulation (standard, section 4.2.4), in one
//! table: [`is_allowed`] says which call is legal in which state.

/// State of one instance. `StepInProgress` and `StepCanceled` never occur: `fmi2DoStep`
/// always completes synchronously.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InstanceState {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// `fmi2DoStep` returned `fmi2Discard`: outputs may be read, the step can be retried
    /// from a saved FMU state, or the simulation terminated.
    StepFailed,
    Terminated,
    /// A function returned `fmi2Error`: only reads, state restore, reset and free remain.
    Error,
}

impl InstanceState {
    pub fn name(self) -> &'static str {
        match self {
            InstanceState::Instantiated => "instantiated",
            InstanceState::InitializationMode => "initialization mode",
            InstanceState::StepComplete => "step complete",
            InstanceState::StepFailed => "step failed",
            InstanceState::Terminated => "terminated",
            InstanceState::Error => "error",
        }
    }
}

/// The instance functions, grouped where the standard treats them alike.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// fmi2GetReal/Integer/Boolean/String.
    GetValues,
    /// fmi2SetReal/Integer/Boolean/String (which variables may be set is decided per
    /// variable by the instance).
    SetValues,
    /// fmi2GetFMUstate, SetFMUstate, FreeFMUstate, SerializedFMUstateSize,
    /// SerializeFMUstate, DeSerializeFMUstate.
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    /// fmi2GetStatus, GetRealStatus, GetIntegerStatus, GetBooleanStatus, GetStringStatus.
    GetStatus,
}

/// Whether `call` is legal in `state`.
///
/// Deviation from the standard, on purpose: `fmi2Terminate` is also accepted (as a no-op
/// or plain transition) in the instantiated, initialization and terminated states, because
/// importers call it in clean-up paths regardless of how far they got.
pub fn is_allowed(call: Call, state: InstanceState) -> bool {
    use Call::*;
    use InstanceState::*;
    match call {
        SetDebugLogging | FreeInstance | Reset | FmuState => true,
        SetupExperiment | EnterInitializationMode => state == Instantiated,
        ExitInitializationMode => state == InitializationMode,
        Terminate => state != Error,
        GetValues | GetDirectionalDerivative => state != Instantiated,
        SetValues | SetRealInputDerivatives => {
            matches!(state, Instantiated | InitializationMode | StepComplete)
        }
        GetRealOutputDerivatives => matches!(state, StepComplete | StepFailed | Terminated | Error),
        DoStep => state == StepComplete,
        CancelStep => false,
        GetStatus => matches!(state, StepComplete | StepFailed | Terminated),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialization() {
        assert!(!is_allowed(Call::DoStep, InstanceState::Instantiated));
        assert!(!is_allowed(Call::DoStep, InstanceState::InitializationMode));
        assert!(is_allowed(Call::DoStep, InstanceState::StepComplete));
        assert!(!is_allowed(Call::DoStep, InstanceState::Terminated));
        assert!(!is_allowed(Call::DoStep, InstanceState::Error));
    }

    #[test]
    fn after_error_only_reads_restore_reset_and_free() {
        let allowed: Vec<Call> = [
            Call::SetDebugLogging,
            Call::FreeInstance,
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::GetValues,
            Call::SetValues,
            Call::FmuState,
            Call::SetRealInputDerivatives,
            Call::DoStep,
            Call::GetStatus,
        ]
        .into_iter()
        .filter(|&c| is_allowed(c, InstanceState::Error))
        .collect();
        assert_eq!(
            allowed,
            [Call::SetDebugLogging, Call::FreeInstance, Call::Reset, Call::GetValues, Call::FmuState]
        );
    }

    #[test]
    fn set_after_terminate_is_refused() {
        assert!(!is_allowed(Call::SetValues, InstanceState::Terminated));
        assert!(is_allowed(Call::GetValues, InstanceState::Terminated));
    }
}
